"""The footsteps a walk definition asks for, resolved against a frame tree (pure)."""

from __future__ import annotations

import math
from typing import NamedTuple

import pinocchio as pin

from behaviors.frames.pose3d import Pose3D
from behaviors.frames.reference_frame_tree import ReferenceFrameTree
from behaviors.nodes.motion.walk_action_definition import WalkActionDefinition
from robot.command_api.footstep_planner import PlannedStep, plan_footsteps


class WalkPlan(NamedTuple):
    """A walk's steps in World and the mid-feet pose it should end at.

    Attributes:
        steps: the footsteps in walking order.
        goal_in_world: the mid-feet goal (for authored footsteps: between the last step of
            each foot, or the current mid-feet frame when only one foot steps).
    """

    steps: list[PlannedStep]
    goal_in_world: pin.SE3


def plan_walk(definition: WalkActionDefinition, frames: ReferenceFrameTree) -> WalkPlan:
    """The steps of a walk from the robot's stance now: what its executor sends on trigger.

    The operator app previews the same plan for a walk that has not started.

    Raises:
        UnknownFrameError: the walk's parent frame is not in ``frames`` (the message names it).
        ValueError: MANUAL_FOOTSTEPS with no footsteps, or step limits that are not positive.
    """
    frame = str(definition.parent_frame_name)
    if definition.mode == "MANUAL_FOOTSTEPS":
        steps = [
            PlannedStep(
                str(step["side"]),
                frames.resolve(
                    Pose3D.from_record({**step, "pitchInDegrees": 0.0, "rollInDegrees": 0.0}), frame
                ),
            )
            for step in definition.footsteps
        ]
        if not steps:
            raise ValueError("MANUAL_FOOTSTEPS with no footsteps; author some or use PLANNER")
        ends = {step.side: step.sole_in_world for step in steps}
        goal = frames.pose_in_world("MidFeetZUp")
        if len(ends) == 2:
            middle = (ends["LEFT"].translation + ends["RIGHT"].translation) / 2
            goal = pin.SE3(ends["LEFT"].rotation, middle)
        return WalkPlan(steps, goal)
    goals = [frames.resolve(Pose3D.from_record(point), frame) for point in definition.waypoints]
    goals.append(frames.resolve(Pose3D.from_record(definition.goal_pose), frame))
    steps = plan_footsteps(
        frames.pose_in_world("LeftSole"),
        frames.pose_in_world("RightSole"),
        goals,
        float(definition.max_step_length),
        math.radians(float(definition.max_step_yaw_in_degrees)),
    )
    return WalkPlan(steps, goals[-1])
