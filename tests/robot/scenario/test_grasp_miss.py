"""Tests of the door scenario's injected grasp miss."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from behaviors.frames.reference_frame_tree import WORLD_FRAME_NAME, ReferenceFrameTree
from robot.scenario.grasp_miss import GraspMiss

BRANCH = "/door/RightPushDoor.json"
PANEL_IN_WORLD = pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, 1.2), np.array([2.4, 0.7, 1.05]))


def _write_panel(frames: ReferenceFrameTree) -> None:
    # as a scene action writes a perceived object's frame: a new frame in place of the old
    if frames.has("DoorPanel"):
        frames.remove("DoorPanel", recursive=True)
    frames.add("DoorPanel", WORLD_FRAME_NAME, PANEL_IN_WORLD)


def _z(frames: ReferenceFrameTree) -> float:
    return float(frames.pose_in_world("DoorPanel").translation[2])


def test_each_new_door_panel_is_lowered_once_until_that_many_branch_leaves_failed() -> None:
    frames = ReferenceFrameTree()
    miss = GraspMiss(2, offset_m=0.1)
    progress: list[tuple[float, str, str]] = [(1.0, "started", "/Identify door/Set up panel")]
    _write_panel(frames)
    # before the branch starts the panel is left as perceived: the door frame derives from it
    assert not miss.lower_door_panel(frames, progress)
    assert _z(frames) == pytest.approx(1.05)
    progress.append((7.0, "started", f"{BRANCH}/Approach lever (right push)/Walk"))
    assert miss.lower_door_panel(frames, progress)
    assert not miss.lower_door_panel(frames, progress)
    assert _z(frames) == pytest.approx(0.95)
    rotation = frames.pose_in_world("DoorPanel").rotation
    assert np.allclose(rotation, PANEL_IN_WORLD.rotation)
    # the approach's own checks fail by design; only the branch's failures count as misses
    progress.append((2.0, "failed", "/Approach door/Skip approach if close enough/Is robot close"))
    progress.append((20.0, "failed", f"{BRANCH}/Unlatch (right push)/Lever turned in the hand"))
    assert miss.active(progress)
    _write_panel(frames)  # the retry's refresh
    assert miss.lower_door_panel(frames, progress) and _z(frames) == pytest.approx(0.95)
    progress.append((40.0, "failed", f"{BRANCH}/Unlatch (right push)/Lever turned in the hand"))
    assert not miss.active(progress)
    _write_panel(frames)
    assert not miss.lower_door_panel(frames, progress) and _z(frames) == pytest.approx(1.05)


def test_a_panel_under_another_frame_is_lowered_in_the_world_and_no_miss_lowers_nothing() -> None:
    frames = ReferenceFrameTree()
    frames.add("Camera", WORLD_FRAME_NAME, pin.SE3(pin.rpy.rpyToMatrix(0.3, 0.0, 0.0), np.ones(3)))
    frames.add("DoorPanel", "Camera", pin.SE3(np.eye(3), np.array([0.5, 0.2, 0.1])))
    before = frames.pose_in_world("DoorPanel")
    progress = [(7.0, "started", f"{BRANCH}/Closed")]
    assert not GraspMiss(0).lower_door_panel(frames, progress)
    assert GraspMiss(1, offset_m=0.1).lower_door_panel(frames, progress)
    after = frames.pose_in_world("DoorPanel")
    assert np.allclose(before.translation - after.translation, [0.0, 0.0, 0.1])
    with pytest.raises(ValueError, match="grasps=-1"):
        GraspMiss(-1)
