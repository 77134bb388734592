"""Keyboard walking: a few footsteps toward the keys, and only when it is allowed."""

from __future__ import annotations

import math

import pytest
from operator_ui.teleop.keyboard_walk import (
    LEFT,
    RIGHT,
    STANCE_WIDTH_M,
    STEP_LENGTH_M,
    STEPS_PER_REQUEST,
    WalkDirection,
    plan_steps,
    teleop_refusal,
)


def test_forward_steps_alternate_feet_and_advance_along_the_heading() -> None:
    steps = plan_steps(1.0, 2.0, math.pi / 2, WalkDirection(forward=1))
    assert [step.side for step in steps] == [LEFT, RIGHT][:STEPS_PER_REQUEST]
    last = steps[-1]
    assert last.y == pytest.approx(2.0 + STEP_LENGTH_M)  # heading +y
    assert abs(steps[0].x - steps[1].x) == pytest.approx(STANCE_WIDTH_M)
    assert all(step.yaw == pytest.approx(math.pi / 2) for step in steps)


def test_turning_in_place_changes_only_the_heading() -> None:
    steps = plan_steps(0.0, 0.0, 0.0, WalkDirection(turn=-1), first_side=RIGHT)
    assert steps[0].side == RIGHT
    assert steps[-1].yaw < 0
    assert math.hypot(steps[-1].x, steps[-1].y) == pytest.approx(STANCE_WIDTH_M / 2)


def test_walking_needs_the_arm_switch_manual_execution_and_a_robot_state() -> None:
    assert "arm" in teleop_refusal(False, False, True)
    assert "automatic execution is on" in teleop_refusal(True, True, True)
    assert "ROBOT_STATE" in teleop_refusal(True, False, False)
    assert teleop_refusal(True, False, True) == ""
