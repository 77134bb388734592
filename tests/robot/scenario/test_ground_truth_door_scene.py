"""Tests of the development aid that puts the door objects into the scene from ground truth."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from behaviors.fields.replica_role import ReplicaRole
from behaviors.sync.scene_replica import SceneReplica
from behaviors.sync.tree_replica import TreeReplica
from robot.scenario.ground_truth_door_scene import GroundTruthDoorScene, door_objects_in_world
from robot.sim.simulation import Simulation

VARIANTS = list(itertools.product(("LEFT", "RIGHT"), ("PUSH", "PULL")))


def _sim(hinge: str, opening: str, **params: float) -> Simulation:
    return Simulation(
        "door", seed=2, hinge=hinge, opening=opening, width_m=0.85, lever_height_m=1.05, **params
    )


@pytest.mark.parametrize(("hinge", "opening"), VARIANTS)
def test_door_panel_sits_on_the_lever_handle_centre_and_points_to_the_hinge(
    hinge: str, opening: str
) -> None:
    sim = _sim(hinge, opening)
    objects = door_objects_in_world(sim.ground_truth_message(), hinge, opening, 0.85, 1.05)
    _, panel, _ = objects["DoorPanel"]
    # the centre of the robot-side handle's axis, where perception puts the door panel frame
    handle = sim.data.geom_xpos[sim.model.geom("door_lever").id]
    assert np.allclose(panel.translation, handle, atol=1e-6)
    kind, frame, extra = objects["DoorFrame"]
    assert kind == "DOOR_FRAME" and extra["door_type"] == f"{hinge}_{opening}"
    hinge_xy = sim.data.xpos[sim.model.body("door_panel").id][:2]
    assert np.allclose(frame.translation[:2], hinge_xy) and frame.translation[2] == 0.0
    # +x of the panel frame runs toward the hinge; +x of the door frame away from the robot
    toward_hinge = frame.translation[:2] - panel.translation[:2]
    assert panel.rotation[:2, 0] @ (toward_hinge / np.linalg.norm(toward_hinge)) > 0.95
    assert frame.rotation[0, 0] > 0.9 and abs(extra["open_angle_in_degrees"]) < 1e-6


def test_open_angle_follows_the_hinge_frozen_detections_stay_derived_objects_follow() -> None:
    sim = _sim("LEFT", "PUSH", start_open_deg=30.0)
    tree = TreeReplica(ReplicaRole.ROBOT)
    scene = SceneReplica(tree)
    door = GroundTruthDoorScene(
        {"hinge": "LEFT", "opening": "PUSH", "width_m": 0.85, "lever_height_m": 1.05}
    )
    assert door.update(scene, sim.ground_truth_message())
    assert scene.objects["DoorFrame"].open_angle_in_degrees == pytest.approx(30.0, abs=0.01)
    assert scene.objects["DoorPanel"].is_established and scene.objects["DoorPanel"].frozen
    scene.objects["door_panel"].frozen = True
    frozen_pose = dict(scene.objects["door_panel"].pose)
    panel_pose = dict(scene.objects["DoorPanel"].pose)
    for _ in range(200):
        sim.step()
    assert not door.update(scene, sim.ground_truth_message(utime=int(0.05e6)))
    assert door.update(scene, sim.ground_truth_message())
    assert scene.objects["door_panel"].pose == frozen_pose
    assert scene.objects["DoorPanel"].pose != panel_pose
    assert 0.0 < scene.objects["DoorFrame"].open_angle_in_degrees < 30.0
    pull = _sim("LEFT", "PULL", start_open_deg=30.0)
    angle = door_objects_in_world(pull.ground_truth_message(), "LEFT", "PULL", 0.85, 1.05)
    assert angle["DoorFrame"][2]["open_angle_in_degrees"] == pytest.approx(-30.0, abs=0.01)


def test_an_injected_miss_lowers_the_door_panel_until_cleared() -> None:
    sim = _sim("RIGHT", "PULL")
    tree = TreeReplica(ReplicaRole.ROBOT)
    scene = SceneReplica(tree)
    params = {"hinge": "RIGHT", "opening": "PULL", "width_m": 0.85, "lever_height_m": 1.05}
    door = GroundTruthDoorScene({**params, "miss_first_grasp_m": 0.1})
    door.update(scene, sim.ground_truth_message())
    missed = dict(scene.objects["DoorPanel"].pose)
    lever = dict(scene.objects["door_lever"].pose)
    door.clear_miss()
    door.update(scene, sim.ground_truth_message())
    assert scene.objects["DoorPanel"].pose["z"] - missed["z"] == pytest.approx(0.1)
    assert scene.objects["door_lever"].pose == lever
