"""The door scenario's injected grasp miss: the door panel estimate put low for the first grasps.

``bin/scenario door --param miss_first_grasp=N`` makes the first N grasps of the lever miss, as a
perception error would, so that the door branch's own authored retry must recover (N = 1), or,
with N above the branch's retries, so that the retries run out and the robot stops in a safe
stance with the failing leaf in the node log. A grasp counts as missed once a leaf of the door
branch fails; until N have, the door panel frame the hands are placed by sits ``offset_m`` too
low, so the hand closes on nothing below the lever and the lever stays up.

Two harnesses apply it: the ground-truth scene (``GroundTruthDoorScene`` lowers the panel object
it writes while ``active``) and, on the perception path, ``lower_door_panel``, which lowers the
door panel frame the scene actions derive from perception each time they write it anew.
"""

from __future__ import annotations

from collections.abc import Iterable

import pinocchio as pin

from behaviors.frames.reference_frame_tree import WORLD_FRAME_NAME, ReferenceFrameTree
from robot.scenario.door_scenario import BRANCHES

MISS_OFFSET_M = 0.10
"""How far below the lever the missed grasps' door panel is put [m]."""
DOOR_PANEL_FRAME = "DoorPanel"

Progress = Iterable[tuple[float, str, str]]
"""A behavior host's leaf events so far: (robot time, event, tree path)."""


def in_door_branch(path: str) -> bool:
    """Whether a tree path lies inside one of the traversal's door branch files."""
    return any(f"/{name}/" in path for name in BRANCHES)


class GraspMiss:
    """The first ``grasps`` grasps miss by ``offset_m``.

    Args:
        grasps: how many grasps miss; 0 is none.
        offset_m: how far below the lever the door panel is put meanwhile [m].
    """

    def __init__(self, grasps: int, offset_m: float = MISS_OFFSET_M) -> None:
        if grasps < 0:
            raise ValueError(f"grasps={grasps}: expected 0 or more grasps to miss")
        self.grasps = grasps
        self.offset_m = offset_m
        self._lowered: object | None = None

    def active(self, progress: Progress) -> bool:
        """Whether grasps still miss: fewer than ``grasps`` door branch leaves have failed."""
        failures = sum(
            1 for _, event, path in progress if event == "failed" and in_door_branch(path)
        )
        return failures < self.grasps

    def lower_door_panel(self, frames: ReferenceFrameTree, progress: Progress) -> bool:
        """Lowers a door panel frame written anew while a door branch runs; True when it did.

        Each write of the frame by a scene action (the set-up, the retry's refresh) is lowered
        once, while ``active``; before the branch starts nothing is touched, so the door frame
        the traversal derives from the panel is perceived as it is.
        """
        events = list(progress)
        if not self.active(events) or not frames.has(DOOR_PANEL_FRAME):
            return False
        if not any(event == "started" and in_door_branch(path) for _, event, path in events):
            return False
        frame = frames.frame(DOOR_PANEL_FRAME)
        if frame is self._lowered:
            return False
        parent = frames.parent_of(DOOR_PANEL_FRAME) or WORLD_FRAME_NAME
        parent_in_world = frames.pose_in_world(parent)
        panel_in_world = frames.pose_in_world(DOOR_PANEL_FRAME)
        lowered = pin.SE3(
            panel_in_world.rotation, panel_in_world.translation - [0.0, 0.0, self.offset_m]
        )
        frames.update(DOOR_PANEL_FRAME, parent_in_world.actInv(lowered))
        self._lowered = frame
        return True
