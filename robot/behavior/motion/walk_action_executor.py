"""Executor of the WalkAction node type."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from behaviors.nodes.motion.walk_action_state import WalkActionState
from lcmtypes import channels, footstep_list_t, footstep_status_t, footstep_t
from robot.behavior.action_executor import ActionExecutor
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.hold_commands import stop_walking
from robot.behavior.motion.trajectory_tracking import MotionCommandError, pose_message
from robot.command_api.command_limits import COMMAND_LIMITS
from robot.command_api.footstep_plan import first_positive
from robot.command_api.footstep_planner import PlannedStep
from robot.command_api.walk_plan import plan_walk

POSITION_TOLERANCE_M = 0.05
"""How close the mid-feet frame must end to the goal [m]."""
YAW_TOLERANCE_DEG = 5.0
"""How close its heading must end to the goal's [deg]."""
FINAL_TRANSFER_S = 0.5
"""The double support after the last step, asked of the robot [s]."""
FOOTSTEP_ID_STRIDE = 1000
"""Footstep ids are ``command_id * FOOTSTEP_ID_STRIDE + index``: unique for walks this short."""
SHOWN_FOOTSTEPS = 100
"""How many of a walk's first steps go into its state for the operators to draw."""


class WalkActionExecutor(ActionExecutor[WalkActionState]):
    """Walks to a goal (through waypoints) with planned steps, or takes authored footsteps.

    Goals, waypoints and footsteps are authored in ``parentFrameName`` and resolved in World
    when the walk starts. The steps go to the controller as one footstep list; the walk
    succeeds when every step has completed and the mid-feet frame is within 5 cm and 5 degrees
    of the goal (for authored footsteps: of the last step pair). Preview plans and commands
    nothing. The steps go into the state's ``plannedFootsteps`` too (soles in World; the
    first ``SHOWN_FOOTSTEPS``), so every operator draws what the robot walks.
    """

    def __init__(self, state: WalkActionState) -> None:
        super().__init__(state)
        self.plan: list[PlannedStep] = []
        self.command_id = 0
        self.completed: set[int] = set()
        self.goal_in_world = pin.SE3.Identity()

    def trigger(self, context: ExecutionContext) -> None:
        definition = self.state.definition
        self.plan, self.goal_in_world = plan_walk(definition, context.frames)
        if len(self.plan) > FOOTSTEP_ID_STRIDE:
            raise MotionCommandError(
                f"a walk of {len(self.plan)} footsteps; one walk takes at most "
                f"{FOOTSTEP_ID_STRIDE} footsteps: add waypoints as separate walks"
            )
        # unset (0) durations take the robot's defaults, so the nominal time is the robot's
        limits = COMMAND_LIMITS
        swing_s = first_positive((float(definition.swing_duration),), limits.swing_duration_s)
        transfer_s = first_positive(
            (float(definition.transfer_duration),), limits.transfer_duration_s
        )
        step_s = swing_s + transfer_s
        self.state.total_footsteps = len(self.plan)
        self.state.planned_footsteps = tuple(
            footstep_record(step) for step in self.plan[:SHOWN_FOOTSTEPS]
        )
        self.state.completed_footsteps = 0
        self.state.nominal_execution_duration = len(self.plan) * step_s + FINAL_TRANSFER_S
        self.completed = set()
        message = footstep_list_t()
        message.execution_mode = footstep_list_t.OVERRIDE
        message.swing_duration_s = float(definition.swing_duration)
        message.swing_height_m = float(definition.swing_height)
        message.transfer_duration_s = float(definition.transfer_duration)
        message.final_transfer_duration_s = FINAL_TRANSFER_S
        # queued now for its id, filled below: the outbox is published after the tick
        self.command_id = context.command(channels.CONTROLLER_FOOTSTEPS, message)
        message.footsteps = []
        for index, step in enumerate(self.plan):
            footstep = footstep_t()
            footstep.footstep_id = self.command_id * FOOTSTEP_ID_STRIDE + index
            footstep.side = footstep_t.LEFT if step.side == "LEFT" else footstep_t.RIGHT
            footstep.sole_pose = pose_message(step.sole_in_world)
            footstep.swing_duration_s = footstep.swing_height_m = 0.0  # the list's defaults
            message.footsteps.append(footstep)
        message.num_footsteps = len(message.footsteps)

    def cancel(self, context: ExecutionContext) -> None:
        """Drops the steps not started; the robot finishes the one it is taking."""
        context.command(*stop_walking())

    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        for event in context.footstep_events:
            if event.command_id == self.command_id and event.status == footstep_status_t.COMPLETED:
                self.completed.add(event.footstep_index)
        self.state.completed_footsteps = len(self.completed)
        mid_feet = context.frames.pose_in_world("MidFeetZUp")
        error = self.goal_in_world.actInv(mid_feet)
        self.state.position_error = float(np.linalg.norm(error.translation[:2]))
        self.state.orientation_error = abs(
            math.degrees(float(pin.rpy.matrixToRpy(error.rotation)[2]))
        )
        if len(self.completed) < len(self.plan):
            return ActionOutcome.RUNNING
        if (
            self.state.position_error <= POSITION_TOLERANCE_M
            and self.state.orientation_error <= YAW_TOLERANCE_DEG
        ):
            return ActionOutcome.SUCCEEDED
        if context.now_s - self.start_s > self.state.nominal_execution_duration:
            self.state.log(
                "ERROR",
                f"all steps done but {self.state.position_error:.3f} m and "
                f"{self.state.orientation_error:.1f} deg from the goal",
                context.now_s,
            )
            return ActionOutcome.FAILED
        return ActionOutcome.RUNNING


def footstep_record(step: PlannedStep) -> dict[str, object]:
    """A planned step as the state's ``plannedFootsteps`` record: side, sole position, yaw."""
    x, y, z = (float(value) for value in step.sole_in_world.translation)
    yaw_deg = math.degrees(float(pin.rpy.matrixToRpy(step.sole_in_world.rotation)[2]))
    return {"side": step.side, "x": x, "y": y, "z": z, "yawInDegrees": yaw_deg}
