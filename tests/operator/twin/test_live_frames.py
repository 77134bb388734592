"""The operator's live frames: robot frames from a state message, scene frames from objects."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest
from operator_ui.twin.live_frames import LiveFrames

from lcmtypes import robot_state_estimate_t
from robot.model.robot_description import load_robot_description


def pose(x: float = 0.0, y: float = 0.0, z: float = 0.0, yaw: float = 0.0) -> dict[str, float]:
    return {
        "x": x,
        "y": y,
        "z": z,
        "yawInDegrees": yaw,
        "pitchInDegrees": 0.0,
        "rollInDegrees": 0.0,
    }


def scene_object(parent: str, **where: float) -> SimpleNamespace:
    return SimpleNamespace(parent_frame_name=parent, pose=pose(**where))


def state_at(x: float, y: float, utime: int = 1) -> robot_state_estimate_t:
    description = load_robot_description()
    message = robot_state_estimate_t()
    message.utime = utime
    message.pelvis_pose.position.x, message.pelvis_pose.position.y = x, y
    message.pelvis_pose.position.z = description.standing_pelvis_height_m
    message.pelvis_pose.orientation.w = 1.0
    message.joint_names = list(description.joint_names)
    message.position = [float(angle) for angle in description.standing_posture]
    message.velocity = [0.0] * len(message.position)
    message.num_joints = len(message.position)
    return message


def test_before_any_state_the_robot_stands_at_the_origin() -> None:
    live = LiveFrames(load_robot_description())
    live.update(None, {})
    mid_feet = live.frames.pose_in_world("MidFeetZUp").translation
    assert mid_feet[:2] == pytest.approx([0.0, 0.0], abs=0.05)  # the feet a little ahead
    assert live.frames.pose_in_world("LeftSole").translation[1] > 0.05
    assert live.problems == []


def test_robot_frames_follow_the_state_and_scene_frames_chain_to_their_parents() -> None:
    live = LiveFrames(load_robot_description())
    live.update(None, {})
    standing = live.frames.pose_in_world("MidFeetZUp").translation.copy()
    objects = {
        "DoorPanel": scene_object("DoorFrame", x=0.8),
        "DoorFrame": scene_object("World", x=2.0, y=1.0, yaw=90.0),
        "Approach": scene_object("MidFeetZUp", x=0.5),
    }
    live.update(state_at(1.0, -1.0), objects)
    frames = live.frames
    moved = frames.pose_in_world("MidFeetZUp").translation - standing
    np.testing.assert_allclose(moved, [1.0, -1.0, 0.0], atol=1e-9)
    np.testing.assert_allclose(frames.pose_in_world("DoorPanel").translation[:2], [2.0, 1.8])
    assert frames.pose_in_world("Approach").translation[0] == pytest.approx(standing[0] + 1.5)
    assert live.problems == []

    live.update(state_at(1.0, -1.0), {"DoorFrame": objects["DoorFrame"]})  # the panel went
    assert not frames.has("DoorPanel") and frames.has("DoorFrame")


def test_objects_that_cannot_be_placed_are_named_with_why() -> None:
    live = LiveFrames(load_robot_description())
    live.update(
        None,
        {
            "Lever": scene_object("DoorPnael"),
            "Pelvis": scene_object("World"),
            "Ok": scene_object("World"),
        },
    )
    assert live.problems == [
        "scene object 'Pelvis' is not drawn: a robot frame has its name",
        "scene object 'Lever' is not drawn: its parent frame 'DoorPnael' is not a frame here",
    ]
    assert live.frames.has("Ok") and not live.frames.has("Lever")
