"""The frames a selected node names, as each widget lists them, resolved in the live frames."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest
from operator_ui.twin.frame_references import reference_markers, references_line
from operator_ui.twin.leaf_overlays import node_frames
from operator_ui.twin.live_frames import LiveFrames

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.control.condition_node_definition import ConditionNodeDefinition
from behaviors.nodes.control.condition_node_state import ConditionNodeState
from behaviors.nodes.motion.arm_action_definition import ArmActionDefinition
from behaviors.nodes.motion.arm_action_state import ArmActionState
from behaviors.nodes.motion.walk_action_definition import WalkActionDefinition
from behaviors.nodes.motion.walk_action_state import WalkActionState
from behaviors.nodes.scene.door_traversal_definition import DoorTraversalDefinition
from behaviors.nodes.scene.door_traversal_state import DoorTraversalState
from behaviors.nodes.scene.scene_action_definition import SceneActionDefinition
from behaviors.nodes.scene.scene_action_state import SceneActionState
from behaviors.registry.node_registry import node_types
from robot.model.robot_description import load_robot_description


def placed(parent: str, x: float) -> SimpleNamespace:
    record = {"x": x, "y": 0.0, "z": 0.0}
    return SimpleNamespace(
        parent_frame_name=parent,
        pose={**record, "yawInDegrees": 0.0, "pitchInDegrees": 0.0, "rollInDegrees": 0.0},
    )


@pytest.fixture(scope="module")
def live() -> LiveFrames:
    frames = LiveFrames(load_robot_description())
    frames.update(
        None,
        {
            "DoorFrame": placed("World", 2.0),
            "DoorPanel": placed("DoorFrame", 0.1),
            "DoorLever": placed("DoorPanel", 0.7),
            "Table": placed("World", -1.0),
        },
    )
    return frames


def shown(state: NodeState, live: LiveFrames) -> list[tuple[str, str, bool]]:
    return [
        (item.reference.field, item.reference.frame_name, item.pose_in_world is not None)
        for item in node_frames(state, live.frames)
    ]


def test_a_hand_goal_names_its_frame_only_while_it_is_a_pose(live: LiveFrames) -> None:
    reach = ArmActionState(
        ArmActionDefinition(name="Reach", mode="HAND_POSE", palm_parent_frame_name="Chest"), 1
    )
    assert shown(reach, live) == [("palmParentFrameName", "Chest", True)]
    (item,) = node_frames(reach, live.frames)
    np.testing.assert_allclose(
        item.pose_in_world.translation, live.frames.pose_in_world("Chest").translation
    )
    preset = ArmActionState(ArmActionDefinition(name="Home", mode="JOINT_PRESET"), 2)
    assert shown(preset, live) == []


def test_a_walk_goal_names_its_frame(live: LiveFrames) -> None:
    walk = WalkActionState(WalkActionDefinition(name="Go", parent_frame_name="DoorPanel"), 3)
    assert shown(walk, live) == [("parentFrameName", "DoorPanel", True)]


def test_a_door_object_names_its_frames_and_those_under_it(live: LiveFrames) -> None:
    door = DoorTraversalState(DoorTraversalDefinition(name="Door"), 4)
    assert shown(door, live) == [
        ("doorFrameObjectName", "DoorFrame", True),
        ("doorFrameObjectName/DoorPanel", "DoorPanel", True),
        ("doorFrameObjectName/DoorLever", "DoorLever", True),
    ]
    markers = reference_markers(node_frames(door, live.frames))
    assert [marker.kind for marker in markers] == ["arrow"] * 9
    assert markers[0].label == "frame DoorFrame x"
    np.testing.assert_allclose(markers[6].position, [2.8, 0.0, 0.0])  # 2.0 + 0.1 + 0.7


def test_a_proximity_test_names_both_frames_and_a_counter_none(live: LiveFrames) -> None:
    near = ConditionNodeState(
        ConditionNodeDefinition(
            name="Near", condition_type="PROXIMITY", frame_name_a="RightPalm", frame_name_b="Table"
        ),
        5,
    )
    assert shown(near, live) == [("frameNameA", "RightPalm", True), ("frameNameB", "Table", True)]
    counter = ConditionNodeState(
        ConditionNodeDefinition(name="Count", condition_type="COUNTER", frame_name_a="Table"), 6
    )
    assert shown(counter, live) == []


def test_a_scene_action_names_its_object_and_source_frames(live: LiveFrames) -> None:
    record = SceneActionDefinition.scene_object_definition.value_type.default(
        objectType="DOOR_PANEL", objectName="Panel", frameNameA="DoorLever", frameNameB="door"
    )
    setup = SceneActionState(
        SceneActionDefinition(name="Set up", scene_object_definition=record), 7
    )
    assert shown(setup, live) == [
        ("sceneObjectDefinition.objectName", "Panel", False),
        ("sceneObjectDefinition.frameNameA", "DoorLever", True),
        ("sceneObjectDefinition.frameNameB", "door", False),
    ]
    clear = SceneActionState(
        SceneActionDefinition(
            name="Clear", scene_action_type="CLEAR_SCENE", scene_object_definition=record
        ),
        8,
    )
    assert shown(clear, live) == []


def test_a_frame_that_does_not_resolve_is_said_never_raised(live: LiveFrames) -> None:
    reach = ArmActionState(
        ArmActionDefinition(name="Grab", mode="HAND_POSE", palm_parent_frame_name="Levr"), 9
    )
    (item,) = node_frames(reach, live.frames)
    assert item.pose_in_world is None
    assert item.problem.startswith("palmParentFrameName: unknown frame 'Levr'")
    assert "MidFeetZUp" in item.problem
    assert item.state() == {
        "field": "palmParentFrameName",
        "frame": "Levr",
        "resolved": False,
        "position": None,
        "problem": item.problem,
    }
    assert reference_markers([item]) == ()
    assert references_line("Grab", [item]) == (
        "Grab refers to: Levr (palmParentFrameName) does not resolve"
    )


def test_every_node_type_lists_its_frames_without_raising(live: LiveFrames) -> None:
    for row in node_types():
        state = row.state_class(row.definition_class(name=row.json_type), 100 + row.type_byte)
        for item in node_frames(state, live.frames):
            assert item.reference.frame_name  # an empty name is no reference
            assert (item.pose_in_world is None) == bool(item.problem)
