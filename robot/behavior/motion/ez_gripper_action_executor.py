"""Executor of the EZGripperAction node type."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from behaviors.nodes.motion.ez_gripper_action_definition import EZGripperActionDefinition
from behaviors.nodes.motion.ez_gripper_action_state import EZGripperActionState
from lcmtypes import channels, gripper_command_t
from robot.behavior.action_executor import ActionExecutor
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.trajectory_tracking import (
    MotionCommandError,
    TaskTracker,
    require_finite,
    robot_description,
)

APERTURE_TOLERANCE_M = 0.005
"""The gripper is done when its measured aperture is this close to the target."""
EXPECTED_SPEED_M_PER_S = 0.05
"""Aperture change per second the expected duration assumes."""
MIN_DURATION_S = 0.5
"""The shortest expected time of a gripper motion."""
SETTLED_WINDOW_S = 0.2
"""Once the controller's trajectory has ended, the fingers must have moved less than"""
SETTLED_MOTION_M = 0.001
"""this much over that window: closed on an object (or open) rather than still moving."""


class EZGripperActionExecutor(ActionExecutor[EZGripperActionState]):
    """Opens or closes the parallel gripper to an aperture, stopping at a force limit.

    The aperture is the sum of the two finger slides; a target beyond the fingers' stroke is
    refused. Done when the measured aperture is within 5 mm of the target, or when the gripper
    task (``right_gripper``) reports our command at progress 1 and the fingers have settled
    (moved under 1 mm in 0.2 s: stopped on what they hold); a command of another node on that
    task fails this one.
    """

    def __init__(self, state: EZGripperActionState) -> None:
        super().__init__(state)
        self.message: Any = None
        self.tracker: TaskTracker | None = None
        self.group = ""
        self.aperture_m = 0.0
        self.samples: list[tuple[float, float]] = []

    def trigger(self, context: ExecutionContext) -> None:
        definition = self.state.definition
        assert isinstance(definition, EZGripperActionDefinition)
        side = str(definition.side)
        description = robot_description()
        hand_type = description.hand_type(side)
        if hand_type != "EZ_GRIPPER":
            raise MotionCommandError(
                f"the {side} hand is a {hand_type}, not an EZ_GRIPPER; "
                "use the other side or an AbilityHandAction"
            )
        self.group = f"{side.lower()}_gripper"
        aperture_m, force_limit_n = require_finite(
            (definition.aperture, definition.force_limit), "aperture, forceLimit"
        )
        indices = list(description.joint_indices(self.group))
        stroke_m = float(np.sum(description.position_upper[indices]))
        if not 0.0 <= aperture_m <= stroke_m:
            raise MotionCommandError(
                f"aperture {aperture_m:.3f} m is outside the gripper's stroke [0, {stroke_m:.3f}] m"
            )
        self.aperture_m = float(aperture_m)
        self.samples = []
        measured_m = self._measured_m(context)
        distance_m = stroke_m if measured_m is None else abs(self.aperture_m - measured_m)
        self.state.nominal_execution_duration = max(
            MIN_DURATION_S, distance_m / EXPECTED_SPEED_M_PER_S
        )
        message = gripper_command_t()
        message.side = gripper_command_t.LEFT if side == "LEFT" else gripper_command_t.RIGHT
        message.aperture = self.aperture_m
        message.force_limit = float(force_limit_n)
        self.message = message
        command_id = context.command(channels.CONTROLLER_GRIPPER_COMMAND, message)
        self.tracker = TaskTracker(
            self.group,
            command_id,
            joint_space=True,
            position_tolerance_m=math.inf,
            angular_tolerance_rad=math.inf,
        )

    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        assert self.tracker is not None
        outcome = self.tracker.update(self.state, context)
        if outcome is ActionOutcome.FAILED:
            return outcome
        measured_m = self._measured_m(context)
        if measured_m is None:
            return outcome
        self.state.measured_aperture = measured_m
        if abs(measured_m - self.aperture_m) <= APERTURE_TOLERANCE_M:
            return ActionOutcome.SUCCEEDED
        self.samples.append((context.now_s, measured_m))
        window = [m for t, m in self.samples if context.now_s - t <= SETTLED_WINDOW_S]
        self.samples = self.samples[-len(window) :]
        covered = context.now_s - self.samples[0][0] >= SETTLED_WINDOW_S * 0.9
        settled = covered and max(window) - min(window) < SETTLED_MOTION_M
        if outcome is ActionOutcome.SUCCEEDED and settled:
            return ActionOutcome.SUCCEEDED
        return ActionOutcome.RUNNING

    def _measured_m(self, context: ExecutionContext) -> float | None:
        names = robot_description().joint_group(self.group)
        if not all(name in context.joint_positions for name in names):
            return None
        slides_m = require_finite(
            (context.joint_positions[name] for name in names), f"measured {self.group} joints"
        )
        return float(np.sum(slides_m))
