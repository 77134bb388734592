"""The footstep planner: strides within the limits, feet ending square, headings on the circle."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from robot.command_api.footstep_planner import plan_footsteps


def _sole(x_m: float, y_m: float, yaw_deg: float) -> pin.SE3:
    return pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, math.radians(yaw_deg)), np.array([x_m, y_m, 0.0]))


def _yaw_deg(pose: pin.SE3) -> float:
    return math.degrees(float(pin.rpy.matrixToRpy(pose.rotation)[2]))


def test_turning_from_a_heading_near_180_deg_turns_from_there() -> None:
    # soles at 179 and -179 deg face 180 deg; their plain average (0 deg) is the wrong way
    left, right = _sole(0.0, -0.09, 179.0), _sole(0.0, 0.09, -179.0)
    goal = _sole(0.0, 0.0, -90.0)
    steps = plan_footsteps(left, right, [goal], 0.35, math.radians(30.0))
    yaws = [_yaw_deg(step.sole_in_world) for step in steps]
    first_turn = math.remainder(math.radians(yaws[0] - 180.0), 2 * math.pi)
    assert math.degrees(first_turn) == pytest.approx(30.0, abs=1e-6)
    assert yaws[-1] == pytest.approx(-90.0, abs=1e-6)
    for before, after in zip([180.0, *yaws], yaws):
        assert abs(math.degrees(math.remainder(math.radians(after - before), 2 * math.pi))) <= 60.0


def test_a_straight_walk_keeps_each_stride_within_the_step_length() -> None:
    left, right = _sole(0.0, 0.09, 0.0), _sole(0.0, -0.09, 0.0)
    steps = plan_footsteps(left, right, [_sole(1.0, 0.0, 0.0)], 0.3, math.radians(20.0))
    assert [s.side for s in steps[:2]] == ["LEFT", "RIGHT"]
    xs = [0.0] + [s.sole_in_world.translation[0] for s in steps]
    assert max(np.diff(xs)) <= 0.3 + 1e-9
    finals = {s.side: s.sole_in_world.translation for s in steps}
    np.testing.assert_allclose(finals["LEFT"][:2], [1.0, 0.09], atol=1e-9)
    np.testing.assert_allclose(finals["RIGHT"][:2], [1.0, -0.09], atol=1e-9)
