"""Reference frames: named rigid frames in a tree rooted at the world, and authored poses."""

from __future__ import annotations

from behaviors.frames.frame_errors import FrameError, UnknownFrameError
from behaviors.frames.pose3d import Pose3D
from behaviors.frames.reference_frame import ReferenceFrame, check_transform
from behaviors.frames.reference_frame_tree import WORLD_FRAME_NAME, ReferenceFrameTree

__all__ = [
    "WORLD_FRAME_NAME",
    "FrameError",
    "Pose3D",
    "ReferenceFrame",
    "ReferenceFrameTree",
    "UnknownFrameError",
    "check_transform",
]
