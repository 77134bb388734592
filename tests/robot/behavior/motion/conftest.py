"""Shared fixtures of the motion executor tests: a scripted robot's frames, status and clock."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from typing import Any

import numpy as np
import pinocchio as pin
import pytest

from behaviors.frames.reference_frame_tree import ReferenceFrameTree
from lcmtypes import task_tracking_t
from robot.behavior.action_executor import ActionExecutor
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.command_api.body_part_intake import BodyPartIntake
from robot.model import load_robot_description
from robot.model.robot_frames import RobotFrames

TICK_S = 0.1


def yawed(yaw_deg: float, x: float = 0.0, y: float = 0.0, z: float = 0.0) -> pin.SE3:
    """A transform turned about z and moved [deg, m]."""
    return pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, math.radians(yaw_deg)), np.array([x, y, z]))


def robot_frames() -> ReferenceFrameTree:
    """Robot frames of a robot standing at (1, 2) facing +y (yaw 90 deg)."""
    frames = ReferenceFrameTree()
    frames.add("MidFeetZUp", "World", yawed(90.0, 1.0, 2.0))
    frames.add("PelvisZUp", "MidFeetZUp", yawed(0.0, z=0.9))
    frames.add("Pelvis", "PelvisZUp", yawed(0.0))
    frames.add("Chest", "Pelvis", yawed(0.0, z=0.3))
    frames.add("LeftPalm", "Chest", yawed(0.0, 0.3, 0.3, -0.2))
    frames.add("RightPalm", "Chest", yawed(0.0, 0.3, -0.3, -0.2))
    return frames


@pytest.fixture
def context() -> ExecutionContext:
    """A context at t = 0 with the robot frames and no status yet."""
    return ExecutionContext(frames=robot_frames())


@pytest.fixture
def report() -> Callable[..., None]:
    """Writes a scripted controller status of one task into a context."""

    def write(
        context: ExecutionContext,
        task_name: str,
        command_id: int,
        progress: float,
        linear_error_m: float = 0.0,
        angular_error_rad: float = 0.0,
    ) -> None:
        task = task_tracking_t()
        task.task_name = task_name
        task.command_id = command_id
        task.active = True
        task.progress = progress
        task.linear_error = linear_error_m
        task.angular_error = angular_error_rad
        context.task_status[task_name] = task

    return write


@pytest.fixture
def tick() -> Callable[..., list[ActionOutcome]]:
    """Steps an executor ``count`` ticks of simulated time; returns the outcomes."""

    def run(executor: ActionExecutor, context: ExecutionContext, count: int = 1) -> list[Any]:
        outcomes = []
        for _ in range(count):
            context.now_s += TICK_S
            outcomes.append(executor.step(context))
        return outcomes

    return run


def standing_intake() -> BodyPartIntake:
    """Both robots' body-part intake with the robot standing still at t = 0."""
    description = load_robot_description()
    frames = RobotFrames(description)
    standing = np.array(description.standing_posture, dtype=float)
    pelvis = pin.SE3(np.eye(3), np.array([0.0, 0.0, description.standing_pelvis_height_m]))
    poses = frames.poses_in_world(pelvis, standing)
    intake = BodyPartIntake(description, poses["MidFeetZUp"].actInv(pelvis))
    intake.observe(0.0, standing, poses)
    return intake


def measure_standing(context: ExecutionContext, joint_names: Iterable[str]) -> None:
    """The joints measured where the standing robot holds them."""
    description = load_robot_description()
    standing = dict(zip(description.joint_names, description.standing_posture, strict=True))
    context.joint_positions.update({name: standing[name] for name in joint_names})


def robot_trajectory_duration_s(kind: str, group: str, message: Any) -> float:
    """How long the trajectory is that a command gives a standing robot's joint group [s]."""
    intake = standing_intake()
    intake.handle(kind, message, walking=False)
    trajectory = intake.joint_queues[group].segments[-1].trajectory
    return trajectory.end_time_s - trajectory.start_time_s
