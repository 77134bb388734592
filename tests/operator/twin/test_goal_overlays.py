"""What screw, leg, pelvis and spine leaves draw in the twin, resolved in the live frames."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pinocchio as pin
import pytest
from operator_ui.twin.leaf_overlays import leaf_overlays
from operator_ui.twin.live_frames import LiveFrames
from operator_ui.twin.twin_overlay import SIDE_RGB, SOLE_HALF_SIZE_M, TwinOverlay
from operator_ui.twin.twin_pose import Marker

from behaviors.frames.pose3d import Pose3D
from behaviors.nodes.motion.leg_action_definition import LegActionDefinition
from behaviors.nodes.motion.leg_action_state import LegActionState
from behaviors.nodes.motion.pelvis_action_definition import PelvisActionDefinition
from behaviors.nodes.motion.pelvis_action_state import PelvisActionState
from behaviors.nodes.motion.screw_primitive_action_definition import (
    ScrewPrimitiveActionDefinition,
)
from behaviors.nodes.motion.screw_primitive_action_state import ScrewPrimitiveActionState
from behaviors.nodes.motion.spine_action_definition import SpineActionDefinition
from behaviors.nodes.motion.spine_action_state import SpineActionState
from robot.model.robot_description import load_robot_description


def pose(
    x: float = 0.0, y: float = 0.0, z: float = 0.0, yaw: float = 0.0, pitch: float = 0.0
) -> dict[str, float]:
    return {
        "x": x,
        "y": y,
        "z": z,
        "yawInDegrees": yaw,
        "pitchInDegrees": pitch,
        "rollInDegrees": 0.0,
    }


@pytest.fixture(scope="module")
def live() -> LiveFrames:
    frames = LiveFrames(load_robot_description())
    hinge = SimpleNamespace(parent_frame_name="World", pose=pose(x=1.0, y=0.3, z=1.0, yaw=90.0))
    frames.update(None, {"Lever": hinge})
    return frames


def by_label(overlay: TwinOverlay, label: str) -> list[Marker]:
    return [marker for marker in overlay.markers if marker.label.startswith(label)]


def test_a_screw_draws_its_axis_and_the_palm_path_to_the_goal(live: LiveFrames) -> None:
    definition = ScrewPrimitiveActionDefinition(
        name="Turn lever",
        side="RIGHT",
        object_frame_name="Lever",
        screw_axis_pose=pose(),
        rotation_in_degrees=-40.0,
        translation=0.0,
    )
    (overlay,) = leaf_overlays([ScrewPrimitiveActionState(definition, 1)], live.frames)
    (axis,) = by_label(overlay, "Turn lever screw axis")
    lever = live.frames.pose_in_world("Lever")
    assert axis.kind == "arrow"
    np.testing.assert_allclose(axis.position, lever.translation)
    # the arrow points along the axis frame's x axis: World +y for a lever yawed 90 deg
    np.testing.assert_allclose(np.reshape(axis.rotation, (3, 3))[:, 2], [0, 1, 0], atol=1e-9)
    path = by_label(overlay, "Turn lever path")
    (goal, origin) = by_label(overlay, "Turn lever palm goal")
    assert len(path) == 11 and goal.kind == "box"
    palm = live.frames.pose_in_world("RightPalm")
    radius = np.linalg.norm(np.cross([0, 1, 0], palm.translation - lever.translation))
    for marker in (*path, origin):  # every point on the circle about the axis
        offset = np.array(marker.position) - lever.translation
        assert np.linalg.norm(np.cross([0, 1, 0], offset)) == pytest.approx(radius)
        assert offset[1] == pytest.approx(palm.translation[1] - lever.translation[1])
    turned = lever.rotation @ pin.rpy.rpyToMatrix(math.radians(-40.0), 0, 0) @ lever.rotation.T
    np.testing.assert_allclose(
        origin.position, lever.translation + turned @ (palm.translation - lever.translation)
    )
    assert overlay.note == "Turn lever: right palm -40 deg about and 0.00 m along the axis in Lever"


def test_an_executing_screw_draws_the_rest_of_its_path(live: LiveFrames) -> None:
    definition = ScrewPrimitiveActionDefinition(
        name="Push", object_frame_name="Lever", translation=0.2, rotation_in_degrees=0.0
    )
    state = ScrewPrimitiveActionState(definition, 2)
    state.is_executing = True
    state.nominal_execution_duration, state.elapsed_execution_time = 2.0, 1.5
    (overlay,) = leaf_overlays([state], live.frames)
    (_, origin) = by_label(overlay, "Push palm goal")
    palm = live.frames.pose_in_world("LeftPalm").translation
    # a quarter of the 0.2 m travel left, along World +y
    np.testing.assert_allclose(origin.position, palm + [0.0, 0.05, 0.0], atol=1e-9)
    assert overlay.note.endswith("(25% left)")


def test_a_leg_draws_its_sole_goal_in_its_parent_frame(live: LiveFrames) -> None:
    definition = LegActionDefinition(
        name="Lift", side="RIGHT", parent_frame_name="MidFeetZUp", foot_pose=pose(0.2, -0.1, 0.1)
    )
    (overlay,) = leaf_overlays([LegActionState(definition, 3)], live.frames)
    (sole,) = overlay.markers
    goal = live.frames.resolve(Pose3D(0.2, -0.1, 0.1), "MidFeetZUp")
    np.testing.assert_allclose(sole.position, goal.translation + [0, 0, SOLE_HALF_SIZE_M[2]])
    assert sole.rgba[:3] == SIDE_RGB["RIGHT"] and sole.kind == "box"
    assert overlay.note.startswith("Lift: right sole goal at (")


def test_a_pelvis_goal_is_a_box_with_its_axes(live: LiveFrames) -> None:
    definition = PelvisActionDefinition(
        name="Crouch", parent_frame_name="MidFeetZUp", pelvis_pose=pose(z=0.8, yaw=30.0)
    )
    (overlay,) = leaf_overlays([PelvisActionState(definition, 4)], live.frames)
    goal = live.frames.resolve(Pose3D(z=0.8, yaw_deg=30.0), "MidFeetZUp")
    assert [marker.kind for marker in overlay.markers] == ["box", "arrow", "arrow", "arrow"]
    for marker in overlay.markers:
        np.testing.assert_allclose(marker.position, goal.translation)
    x_axis = np.reshape(overlay.markers[1].rotation, (3, 3))[:, 2]
    np.testing.assert_allclose(x_axis, goal.rotation[:, 0], atol=1e-9)


def test_a_chest_goal_is_its_orientation_at_the_chest_and_joint_angles_draw_nothing(
    live: LiveFrames,
) -> None:
    definition = SpineActionDefinition(
        name="Lean",
        mode="CHEST_POSE",
        chest_parent_frame_name="PelvisZUp",
        chest_pose=pose(x=5.0, pitch=20.0),
    )
    (overlay,) = leaf_overlays([SpineActionState(definition, 5)], live.frames)
    chest = live.frames.pose_in_world("Chest").translation
    expected = live.frames.resolve(Pose3D(pitch_deg=20.0), "PelvisZUp").rotation
    z_axis = np.reshape(overlay.markers[2].rotation, (3, 3))[:, 2]
    np.testing.assert_allclose(z_axis, expected[:, 2], atol=1e-9)
    for marker in overlay.markers:  # the position (x 5 m) is not used by the executor
        np.testing.assert_allclose(marker.position, chest)
    joints = SpineActionState(SpineActionDefinition(name="Bend", mode="JOINT_ANGLES"), 6)
    assert leaf_overlays([joints], live.frames) == []


def test_a_goal_in_a_frame_that_does_not_resolve_is_named(live: LiveFrames) -> None:
    leaves = [
        ScrewPrimitiveActionState(
            ScrewPrimitiveActionDefinition(name="S", object_frame_name="Q"), 7
        ),
        LegActionState(LegActionDefinition(name="L", parent_frame_name="Q"), 8),
        PelvisActionState(PelvisActionDefinition(name="P", parent_frame_name="Q"), 9),
        SpineActionState(
            SpineActionDefinition(name="C", mode="CHEST_POSE", chest_parent_frame_name="Q"), 10
        ),
    ]
    overlays = leaf_overlays(leaves, live.frames)
    assert [overlay.markers for overlay in overlays] == [()] * 4
    for overlay, name in zip(overlays, "SLPC"):
        assert overlay.problem.startswith(f"{name}: unknown frame 'Q'")
        assert "MidFeetZUp" in overlay.problem
