"""Executor of the AbilityHandAction node type."""

from __future__ import annotations

import math
from collections.abc import Mapping
from types import MappingProxyType
from typing import Any

import numpy as np

from behaviors.nodes.motion.ability_hand_action_definition import AbilityHandActionDefinition
from behaviors.nodes.motion.ability_hand_action_state import AbilityHandActionState
from lcmtypes import channels, dexterous_hand_command_t
from robot.behavior.action_executor import ActionExecutor
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.trajectory_tracking import (
    FloatArray,
    MotionCommandError,
    TaskTracker,
    check_joint_targets,
    joint_targets_rad,
    require_finite,
    robot_description,
)
from robot.command_api.hand_motion_durations import (
    expected_duration_s,
    hand_trajectory_duration_s,
)

GRIPS_RAD: Mapping[str, tuple[float, ...]] = MappingProxyType(
    {
        "OPEN": (0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        "CLOSE": (1.5, 1.5, 1.5, 1.5, 1.2, -1.2),
        "PINCH": (1.2, 0.2, 0.2, 0.2, 1.0, -1.4),
        "POINT": (0.0, 1.5, 1.5, 1.5, 1.1, -0.8),
        "RELAX": (0.35, 0.35, 0.35, 0.35, 0.3, -0.5),
    }
)
"""Grip presets: index, middle, ring, pinky, thumb flexor, thumb rotator [rad]."""

STALL_TIME_S = 1.0
"""Without this long of progress the fingers wiggle, when the node asks for it."""
STALL_MOTION_RAD = math.radians(1.0)
"""Joint travel that counts as progress."""
WIGGLE_RAD = math.radians(10.0)
"""How far the wiggle opens each actuator towards the OPEN grip."""
WIGGLE_OPEN_S = 0.3
"""How long the wiggle stays open before closing to the target again."""


class AbilityHandActionExecutor(ActionExecutor[AbilityHandActionState]):
    """Drives the six actuators of the dexterous hand to a grip preset or to joint targets.

    Targets outside the joint limits and non-positive speeds are refused. It expects the motion
    to take what the robots' hand trajectory takes (``robot.command_api.hand_motion_durations``).
    Completion: WAIT after
    ``waitDuration``; TOLERANCE when every measured joint is within ``toleranceInDegrees``;
    CUMULATIVE_MOTION when the joints have travelled ``cumulativeMotionInDegrees`` in total.
    With ``wiggleOnStall``, a hand that has made no progress for 1 s opens a little and closes
    again (logged). A command of another node on the hand's task fails this one.
    """

    def __init__(self, state: AbilityHandActionState) -> None:
        super().__init__(state)
        self.message: Any = None
        self.tracker: TaskTracker | None = None
        self.group = ""
        self.side = ""
        self.targets_rad: FloatArray = np.zeros(6)
        self.velocities_rad_s: FloatArray = np.zeros(6)
        self.last_positions_rad: FloatArray | None = None
        self.travel_at_progress_rad = 0.0
        self.last_progress_s = 0.0
        self.wiggle_close_s: float | None = None

    def trigger(self, context: ExecutionContext) -> None:
        definition = self.state.definition
        self.side = str(definition.side)
        hand_type = robot_description().hand_type(self.side)
        if hand_type != "ABILITY_HAND":
            raise MotionCommandError(
                f"the {self.side} hand is a {hand_type}, not an ABILITY_HAND; "
                "use the other side or an EZGripperAction"
            )
        self.group = f"{self.side.lower()}_hand"
        if definition.mode == "PRESET":
            grip = str(definition.grip)
            self.targets_rad = check_joint_targets(
                self.group, np.array(GRIPS_RAD[grip]), f"grip {grip}"
            )
        else:
            self.targets_rad = joint_targets_rad(
                self.group, definition.joint_targets_in_degrees, "jointTargetsInDegrees"
            )
        velocities = require_finite(
            definition.joint_velocities_in_degrees_per_second, "jointVelocitiesInDegreesPerSecond"
        )
        if (velocities <= 0.0).any():
            raise MotionCommandError(
                f"jointVelocitiesInDegreesPerSecond must be positive, got {velocities.tolist()}"
            )
        self.velocities_rad_s = np.radians(velocities)
        measured = self._measured(context)
        self.state.nominal_execution_duration = self._expected_duration_s(definition, measured)
        self.last_positions_rad = measured
        self.state.cumulative_motion = 0.0
        self.travel_at_progress_rad = 0.0
        self.last_progress_s = context.now_s
        self.wiggle_close_s = None
        self.message = self._command_message(self.targets_rad)
        command_id = context.command(channels.CONTROLLER_HAND_COMMAND, self.message)
        self.tracker = TaskTracker(
            self.group,
            command_id,
            joint_space=True,
            angular_tolerance_rad=math.radians(definition.tolerance_in_degrees),
        )

    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        definition = self.state.definition
        assert self.tracker is not None
        other_id = self.tracker.superseded_by(context)
        if other_id is not None:
            self.state.log(
                "ERROR",
                f"hand command {self.tracker.command_id} was superseded by command {other_id}",
                context.now_s,
            )
            return ActionOutcome.FAILED
        elapsed_s = context.now_s - self.start_s
        if definition.completion == "WAIT":
            done = elapsed_s >= definition.wait_duration
            return ActionOutcome.SUCCEEDED if done else ActionOutcome.RUNNING
        measured = self._measured(context)
        if measured is None:
            return ActionOutcome.RUNNING
        self._track(measured, context.now_s)
        if definition.completion == "TOLERANCE":
            if self.state.joint_error <= definition.tolerance_in_degrees:
                return ActionOutcome.SUCCEEDED
        elif self.state.cumulative_motion >= definition.cumulative_motion_in_degrees:
            return ActionOutcome.SUCCEEDED
        if definition.wiggle_on_stall:
            self._wiggle(context)
        return ActionOutcome.RUNNING

    def _measured(self, context: ExecutionContext) -> FloatArray | None:
        names = robot_description().joint_group(self.group)
        if not all(name in context.joint_positions for name in names):
            return None
        return require_finite(
            (context.joint_positions[name] for name in names), f"measured {self.group} joints"
        )

    def _expected_duration_s(
        self, definition: AbilityHandActionDefinition, measured: FloatArray | None
    ) -> float:
        if definition.completion == "WAIT":
            return float(definition.wait_duration)
        if measured is None:  # not measured yet: assume a full stroke
            description = robot_description()
            indices = list(description.joint_indices(self.group))
            lower, upper = description.position_lower[indices], description.position_upper[indices]
            measured = np.where(self.targets_rad - lower > upper - self.targets_rad, lower, upper)
        return expected_duration_s(
            hand_trajectory_duration_s(measured, self.targets_rad, self.velocities_rad_s)
        )

    def _track(self, measured: FloatArray, now_s: float) -> None:
        self.state.joint_error = math.degrees(float(np.max(np.abs(self.targets_rad - measured))))
        if self.last_positions_rad is not None:
            step_rad = float(np.sum(np.abs(measured - self.last_positions_rad)))
            self.state.cumulative_motion = self.state.cumulative_motion + math.degrees(step_rad)
        self.last_positions_rad = measured
        travel_rad = math.radians(self.state.cumulative_motion)
        if travel_rad - self.travel_at_progress_rad >= STALL_MOTION_RAD:
            self.travel_at_progress_rad = travel_rad
            self.last_progress_s = now_s

    def _wiggle(self, context: ExecutionContext) -> None:
        assert self.tracker is not None
        if self.wiggle_close_s is not None:
            if context.now_s >= self.wiggle_close_s:
                self.wiggle_close_s = None
                self.last_progress_s = context.now_s
                self.message = self._command_message(self.targets_rad)
                self.tracker.follow(context.command(channels.CONTROLLER_HAND_COMMAND, self.message))
            return
        stalled_s = context.now_s - self.last_progress_s
        if stalled_s < STALL_TIME_S:
            return
        opening_rad = np.clip(
            np.array(GRIPS_RAD["OPEN"]) - self.targets_rad, -WIGGLE_RAD, WIGGLE_RAD
        )
        self.state.log(
            "WARN",
            f"no progress for {stalled_s:.1f} s (error {self.state.joint_error:.1f} deg); "
            f"wiggling: open {math.degrees(WIGGLE_RAD):.0f} deg, then close",
            context.now_s,
        )
        self.wiggle_close_s = context.now_s + WIGGLE_OPEN_S
        wiggle_message = self._command_message(self.targets_rad + opening_rad)
        self.tracker.follow(context.command(channels.CONTROLLER_HAND_COMMAND, wiggle_message))

    def _command_message(self, targets_rad: FloatArray) -> Any:
        message = dexterous_hand_command_t()
        message.side = (
            dexterous_hand_command_t.LEFT if self.side == "LEFT" else dexterous_hand_command_t.RIGHT
        )
        message.mode = dexterous_hand_command_t.MODE_POSITION
        message.positions = [float(v) for v in targets_rad]
        message.velocities = [float(v) for v in self.velocities_rad_s]
        return message
