"""Executor of the EZGripperAction node type."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from behaviors.nodes.motion.ez_gripper_action_state import EZGripperActionState
from lcmtypes import channels, gripper_command_t
from robot.behavior.action_executor import ActionExecutor
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.trajectory_tracking import (
    FloatArray,
    MotionCommandError,
    TaskTracker,
    require_finite,
    robot_description,
)
from robot.command_api.command_parsing import gripper_slides
from robot.command_api.hand_motion_durations import (
    expected_duration_s,
    gripper_trajectory_duration_s,
)

APERTURE_TOLERANCE_M = 0.005
"""The gripper is done when its measured aperture is this close to the target."""
SETTLED_WINDOW_S = 0.2
"""Once the controller's trajectory has ended, the fingers must have moved less than"""
SETTLED_MOTION_M = 0.001
"""this much over that window: closed on an object (or open) rather than still moving."""


class EZGripperActionExecutor(ActionExecutor[EZGripperActionState]):
    """Opens or closes the parallel gripper to an aperture, stopping at a force limit.

    The aperture is the sum of the two finger slides; a target beyond the fingers' stroke is
    refused. It expects the motion to take what the robots' gripper trajectory takes
    (``robot.command_api.hand_motion_durations``). Done when the measured aperture is within
    5 mm of the target, or when the gripper task (``right_gripper``) reports our command at
    progress 1 and the fingers have settled (moved under 1 mm in 0.2 s: stopped on what they
    hold); a command of another node on that task fails this one.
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
        message = gripper_command_t()
        message.side = gripper_command_t.LEFT if side == "LEFT" else gripper_command_t.RIGHT
        message.aperture = self.aperture_m
        message.force_limit = float(force_limit_n)
        self.message = message
        measured = self._measured_slides(context)
        if measured is None:  # not measured yet: assume a full stroke
            measured = np.where(
                message.aperture > 0.5 * stroke_m,
                description.position_lower[indices],
                description.position_upper[indices],
            )
        self.state.nominal_execution_duration = expected_duration_s(
            gripper_trajectory_duration_s(measured, gripper_slides(message, description))
        )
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

    def _measured_slides(self, context: ExecutionContext) -> FloatArray | None:
        names = robot_description().joint_group(self.group)
        if not all(name in context.joint_positions for name in names):
            return None
        return require_finite(
            (context.joint_positions[name] for name in names), f"measured {self.group} joints"
        )

    def _measured_m(self, context: ExecutionContext) -> float | None:
        slides_m = self._measured_slides(context)
        return None if slides_m is None else float(np.sum(slides_m))
