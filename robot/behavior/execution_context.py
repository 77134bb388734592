"""What executors see each tick: robot time, frames, preview mode, and the jump request."""

from __future__ import annotations

from dataclasses import dataclass, field

from behaviors.frames.reference_frame_tree import ReferenceFrameTree


@dataclass
class ExecutionContext:
    """The inputs of one executor tick; executors read time and frames only from here.

    Attributes:
        now_s: robot time [s].
        frames: the live reference-frame tree (robot and scene frames).
        preview: actions show what they would do and command nothing.
        jump_to: set by a goto: the name of the node execution continues at ("Next" for none).
    """

    now_s: float = 0.0
    frames: ReferenceFrameTree = field(default_factory=ReferenceFrameTree)
    preview: bool = False
    jump_to: str | None = None
