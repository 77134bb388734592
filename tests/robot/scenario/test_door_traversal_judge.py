"""Tests of the door traversal's ground-truth judge."""

from __future__ import annotations

import math

from lcmtypes import ground_truth_t, pose3d_t, quaternion_t, vector3d_t
from robot.scenario.door_traversal_judge import DoorTraversalJudge


def _pose(x: float, y: float, z: float, yaw: float = 0.0) -> pose3d_t:
    pose = pose3d_t()
    pose.position = vector3d_t()
    pose.position.x, pose.position.y, pose.position.z = x, y, z
    pose.orientation = quaternion_t()
    pose.orientation.w, pose.orientation.z = math.cos(yaw / 2), math.sin(yaw / 2)
    pose.orientation.x = pose.orientation.y = 0.0
    return pose


def _truth(time_s: float, x: float, y: float, z: float = 0.9) -> ground_truth_t:
    truth = ground_truth_t()
    truth.utime = int(time_s * 1e6)
    truth.pelvis_pose = _pose(x, y, z)
    truth.body_names = ["door_frame"]
    truth.body_poses = [_pose(2.0, 0.0, 0.0, math.radians(90.0))]
    return truth


def _walk(judge: DoorTraversalJudge, points: list[tuple[float, float]], z: float = 0.9) -> None:
    start_s = judge.robot_time_s + 0.1
    for i, (x, y) in enumerate(points):
        judge.add(_truth(start_s + 0.1 * i, x, y, z))


def test_through_the_doorway_far_enough_and_standing_succeeds() -> None:
    # the door faces +y (yawed 90 degrees): the far side is +y
    judge = DoorTraversalJudge(width_m=0.9, min_pelvis_height_m=0.6)
    _walk(judge, [(2.0, -1.0 + 0.1 * i) for i in range(17)])
    assert judge.past and not judge.succeeded
    _walk(judge, [(2.0, 0.6)] * 12)
    assert judge.succeeded and not judge.fell


def test_around_the_door_does_not_count() -> None:
    judge = DoorTraversalJudge(width_m=0.9, min_pelvis_height_m=0.6)
    _walk(judge, [(3.0, -1.0 + 0.1 * i) for i in range(17)] + [(3.0, 0.6)] * 12)
    assert judge.crossed_in_doorway is False and not judge.succeeded


def test_a_fall_fails_even_past_the_door() -> None:
    judge = DoorTraversalJudge(width_m=0.9, min_pelvis_height_m=0.6)
    _walk(judge, [(2.0, -1.0 + 0.1 * i) for i in range(17)])
    _walk(judge, [(2.0, 0.7)] * 12, z=0.3)
    assert judge.fell and not judge.succeeded
