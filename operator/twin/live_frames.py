"""The operator's live frame tree: robot frames from ROBOT_STATE, scene frames from the replica."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import pinocchio as pin

from behaviors.frames.pose3d import Pose3D
from behaviors.frames.reference_frame_tree import WORLD_FRAME_NAME, ReferenceFrameTree
from robot.model.robot_description import RobotDescription
from robot.model.robot_frames import ROBOT_FRAME_NAMES, RobotFrames, from_state_message


class LiveFrames:
    """The frames a behavior's poses are resolved in, as the robot's executor holds them.

    Robot frames (Pelvis, Chest, the palms and soles, MidFeetZUp, ...) come from the latest
    ``ROBOT_STATE`` by the same forward kinematics as the robot's (``RobotFrames``); before
    any, the robot stands in its nominal stance at the origin. Scene objects are frames under
    their parent frame at their pose, as the scene replica holds them.

    Attributes:
        frames: the tree (World, robot frames, scene object frames).
        problems: scene objects left out, with why (a parent that is not a frame).

    Args:
        description: the robot description.
    """

    def __init__(self, description: RobotDescription) -> None:
        self._robot = RobotFrames(description)
        self.frames = ReferenceFrameTree()
        self.problems: list[str] = []
        self._standing = pin.SE3(
            np.eye(3), np.array([0.0, 0.0, float(description.standing_pelvis_height_m)])
        )
        self._state_utime: int | None = None
        self._robot.update(self.frames, self._standing, {})
        self._scene_names: list[str] = []

    def update(self, robot_state: Any, scene_objects: Mapping[str, Any]) -> None:
        """Take the newest ``robot_state_estimate_t`` (or None) and the scene's objects.

        A state message whose joints the model does not know leaves the robot frames as they
        were and says so in ``problems``.
        """
        self.problems = []
        utime = None if robot_state is None else int(robot_state.utime)
        if utime != self._state_utime:
            try:
                if robot_state is None:
                    self._robot.update(self.frames, self._standing, {})
                else:
                    self._robot.update(self.frames, *from_state_message(robot_state))
                self._state_utime = utime
            except Exception as error:  # noqa: BLE001 - a foreign state message: say why
                self.problems.append(f"{type(error).__name__}: {error}")
        for name in self._scene_names:
            if self.frames.has(name):
                self.frames.remove(name, recursive=True)
        self._scene_names = []
        reserved = {WORLD_FRAME_NAME, *ROBOT_FRAME_NAMES}
        waiting = {name: item for name, item in scene_objects.items() if name not in reserved}
        for name in sorted(set(scene_objects) & reserved):
            self.problems.append(f"scene object '{name}' is not drawn: a robot frame has its name")
        while waiting:
            placed = [
                name
                for name, item in waiting.items()
                if self.frames.has(str(item.parent_frame_name))
            ]
            if not placed:
                break
            for name in placed:
                item = waiting.pop(name)
                pose = Pose3D.from_record(item.pose).to_se3()
                self.frames.add(name, str(item.parent_frame_name), pose)
                self._scene_names.append(name)
        for name, item in sorted(waiting.items()):
            self.problems.append(
                f"scene object '{name}' is not drawn: its parent frame "
                f"'{item.parent_frame_name}' is not a frame here"
            )
