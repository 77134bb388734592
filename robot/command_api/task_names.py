"""The body-part tasks whose tracking TASK_STATUS reports, in its order."""

from __future__ import annotations

TASK_NAMES = (
    "neck",
    "left_arm",
    "right_arm",
    "spine",
    "pelvis",
    "left_foot",
    "right_foot",
    "left_hand",
    "right_gripper",
    "footsteps",
    "whole_body",
)
