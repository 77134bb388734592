"""The established detections in the behavior scene: appear, freeze, leave, come back."""

from __future__ import annotations

import numpy as np

from behaviors.fields.replica_role import ReplicaRole
from behaviors.sync.scene_replica import SceneReplica
from behaviors.sync.tree_replica import TreeReplica
from robot.scene.detection_scene_writer import DetectionSceneWriter
from robot.scene.persistent_detections import Observation, PersistentDetections


def lever(x: float = 2.0) -> Observation:
    return Observation("door_lever", 0.9, np.array([x, 0.3, 1.0]))


def feed(
    writer: DetectionSceneWriter, scene: SceneReplica, start: int, stop: int, x: float
) -> None:
    for frame in range(start, stop):
        writer.write(scene, frame * 0.1, [(frame * 0.1, [lever(x)])])


def test_an_established_detection_becomes_a_detected_only_object() -> None:
    scene = SceneReplica(TreeReplica(ReplicaRole.ROBOT))
    writer = DetectionSceneWriter(PersistentDetections())
    feed(writer, scene, 0, 3, 2.0)
    assert "door_lever" not in scene.objects  # not established yet
    feed(writer, scene, 3, 10, 2.0)
    item = scene.objects["door_lever"]
    assert item.object_type == "YOLO_ONLY" and item.is_established
    assert item.pose["x"] == 2.0 and item.history_size >= 6
    assert item.last_seen_time == 0.9 and item.confidence == 0.9


def test_freezing_the_scene_object_freezes_the_detection() -> None:
    scene = SceneReplica(TreeReplica(ReplicaRole.ROBOT))
    writer = DetectionSceneWriter(PersistentDetections())
    feed(writer, scene, 0, 10, 2.0)
    scene.set_field("door_lever", "frozen", True)
    feed(writer, scene, 10, 30, 2.3)
    assert scene.objects["door_lever"].pose["x"] == 2.0


def test_a_removed_object_must_be_established_again_and_a_lost_one_leaves() -> None:
    scene = SceneReplica(TreeReplica(ReplicaRole.ROBOT))
    writer = DetectionSceneWriter(PersistentDetections())
    feed(writer, scene, 0, 10, 2.0)
    scene.remove("door_lever")
    feed(writer, scene, 10, 12, 2.0)
    assert "door_lever" not in scene.objects
    feed(writer, scene, 12, 20, 2.0)
    assert scene.objects["door_lever"].is_established
    writer.write(scene, 5.0)  # unseen for 3 s
    assert "door_lever" not in scene.objects


def test_a_derived_object_of_the_same_name_is_left_alone() -> None:
    scene = SceneReplica(TreeReplica(ReplicaRole.ROBOT))
    scene.put("door_lever", object_type="DOOR_PANEL", is_established=True)
    writer = DetectionSceneWriter(PersistentDetections())
    feed(writer, scene, 0, 10, 2.0)
    assert scene.objects["door_lever"].object_type == "DOOR_PANEL"
