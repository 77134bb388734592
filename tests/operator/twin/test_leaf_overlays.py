"""Leaf overlays: walk previews and executed steps, palm goals, and frames that do not resolve."""

from __future__ import annotations

import numpy as np
import pytest
from operator_ui.twin.leaf_overlays import leaf_overlays
from operator_ui.twin.live_frames import LiveFrames
from operator_ui.twin.twin_overlay import DONE_RGBA, SOLE_HALF_SIZE_M

from behaviors.frames.pose3d import Pose3D
from behaviors.nodes.motion.arm_action_definition import ArmActionDefinition
from behaviors.nodes.motion.arm_action_state import ArmActionState
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition
from behaviors.nodes.motion.wait_action_state import WaitActionState
from behaviors.nodes.motion.walk_action_definition import WalkActionDefinition
from behaviors.nodes.motion.walk_action_state import WalkActionState
from robot.command_api.walk_plan import plan_walk
from robot.model.robot_description import load_robot_description


@pytest.fixture(scope="module")
def live() -> LiveFrames:
    frames = LiveFrames(load_robot_description())
    frames.update(None, {})
    return frames


def test_a_walk_not_started_shows_the_plan_its_executor_would_send(live: LiveFrames) -> None:
    definition = WalkActionDefinition(name="Forward", goal_pose={"x": 1.0, "yawInDegrees": 30.0})
    (overlay,) = leaf_overlays([WalkActionState(definition, 1)], live.frames)
    plan = plan_walk(definition, live.frames)
    assert len(overlay.markers) == len(plan.steps) > 2
    for marker, step in zip(overlay.markers, plan.steps):
        assert marker.kind == "box" and marker.size == SOLE_HALF_SIZE_M
        np.testing.assert_allclose(
            marker.position, step.sole_in_world.translation + [0, 0, SOLE_HALF_SIZE_M[2]]
        )
        np.testing.assert_allclose(
            np.reshape(marker.rotation, (3, 3)), step.sole_in_world.rotation, atol=1e-9
        )
    assert overlay.note == f"Forward: preview of {len(plan.steps)} steps from the stance now"
    assert overlay.problem == ""


def test_an_executing_walk_shows_the_steps_the_robot_sent_done_ones_grey(
    live: LiveFrames,
) -> None:
    state = WalkActionState(WalkActionDefinition(name="Go", goal_pose={"x": 5.0}), 1)
    state.is_executing = True
    state.planned_footsteps = (
        {"side": "LEFT", "x": 0.3, "y": 0.1, "z": 0.0, "yawInDegrees": 0.0},
        {"side": "RIGHT", "x": 0.6, "y": -0.1, "z": 0.0, "yawInDegrees": 90.0},
    )
    state.total_footsteps, state.completed_footsteps = 2, 1
    (overlay,) = leaf_overlays([state], live.frames)
    first, second = overlay.markers
    assert first.rgba == DONE_RGBA and second.rgba != DONE_RGBA
    assert second.position[:2] == pytest.approx((0.6, -0.1))
    np.testing.assert_allclose(np.reshape(second.rotation, (3, 3))[:, 0], [0, 1, 0], atol=1e-9)
    assert overlay.note == "Go: walking, step 1 of 2 done"


def test_a_palm_goal_resolves_in_its_parent_frame(live: LiveFrames) -> None:
    palm = {
        "x": 0.4,
        "y": -0.2,
        "z": 0.1,
        "yawInDegrees": 0,
        "pitchInDegrees": 0,
        "rollInDegrees": 0,
    }
    definition = ArmActionDefinition(
        name="Reach", side="RIGHT", mode="HAND_POSE", palm_parent_frame_name="Chest", palm_pose=palm
    )
    (overlay,) = leaf_overlays([ArmActionState(definition, 2)], live.frames)
    expected = live.frames.resolve(Pose3D.from_record(palm), "Chest")
    assert [marker.kind for marker in overlay.markers] == ["box", "sphere"]
    np.testing.assert_allclose(overlay.markers[0].position, expected.translation)
    assert overlay.note.startswith("Reach: right palm goal at (")


def test_leaves_without_geometry_draw_nothing(live: LiveFrames) -> None:
    joints = ArmActionState(ArmActionDefinition(name="Home", mode="JOINT_PRESET"), 3)
    pause = WaitActionState(WaitActionDefinition(name="Pause"), 4)
    assert leaf_overlays([joints, pause], live.frames) == []


def test_a_frame_that_does_not_resolve_is_named_never_raised(live: LiveFrames) -> None:
    walk = WalkActionState(WalkActionDefinition(name="To door", parent_frame_name="DoorFrame"), 5)
    reach = ArmActionState(
        ArmActionDefinition(name="Grab", mode="HAND_POSE", palm_parent_frame_name="Lever"), 6
    )
    overlays = leaf_overlays([walk, reach], live.frames)
    assert [overlay.markers for overlay in overlays] == [(), ()]
    assert "To door:" in overlays[0].problem and "DoorFrame" in overlays[0].problem
    assert "Grab:" in overlays[1].problem and "Lever" in overlays[1].problem
    assert "MidFeetZUp" in overlays[0].problem  # the known frames are listed
