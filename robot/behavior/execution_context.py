"""What executors see each tick: robot time, state, frames, controller status, and an outbox."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from behaviors.frames.reference_frame_tree import ReferenceFrameTree
from behaviors.nodes.base.node_state import NodeState


@dataclass
class ExecutionContext:
    """The inputs and outputs of one executor tick; executors do no I/O of their own.

    The behavior process fills the inputs from LCM before the tick and publishes the outbox
    after it, so executors are tested without LCM.

    Attributes:
        now_s: robot time [s].
        frames: the live reference-frame tree: robot frames (Pelvis, PelvisZUp, Chest, Head,
            Camera, LeftPalm, RightPalm, LeftSole, RightSole, MidFeetZUp) and scene frames.
        robot_state: the newest ``robot_state_estimate_t``, or None before the first.
        joint_positions: joint name -> position of that state [rad].
        task_status: task name -> newest ``task_tracking_t`` from the controller.
        controller_status: the newest ``controller_status_t``, or None.
        footstep_events: ``footstep_status_t`` messages received since the last tick.
        scene: the robot's behavior scene (a ``SceneReplica``), or None where there is none.
        point_cloud: the newest world point cloud from perception (a ``ScenePointCloud``), or
            None before the first.
        last_detections_time_s: robot time of the newest DETECTIONS from perception, None before
            the first [s].
        preview: actions show what they would do and command nothing.
        outbox: (channel, LCM message) pairs to publish after the tick.
        jump_to: set by a goto: the name of the node execution continues at ("Next" for none).
        ai2r_commands: decoded ``ai2r_command_t`` received since the last tick, for AI2R nodes.
        next_leaf: written by the root executor before the nodes' updates: the leaf at the next
            execution index, or None past the end.
        automatic_execution: written by the root executor before the updates: whether
            automatic execution is on.
        goto_request: set by an AI2R node's update: the node to continue at; the root executor
            moves the next execution index to its first leaf, clears failure flags and turns
            automatic execution on, after the updates of the tick.
        stop_automatic_execution: set by a node's ``entry`` hook (an AI2R run that reached
            its end): the root executor turns automatic execution off and starts nothing more
            this tick.
    """

    now_s: float = 0.0
    frames: ReferenceFrameTree = field(default_factory=ReferenceFrameTree)
    robot_state: Any = None
    joint_positions: dict[str, float] = field(default_factory=dict)
    task_status: dict[str, Any] = field(default_factory=dict)
    controller_status: Any = None
    footstep_events: list[Any] = field(default_factory=list)
    scene: Any = None
    point_cloud: Any = None
    last_detections_time_s: float | None = None
    preview: bool = False
    outbox: list[tuple[str, Any]] = field(default_factory=list)
    jump_to: str | None = None
    ai2r_commands: list[Any] = field(default_factory=list)
    next_leaf: NodeState | None = None
    automatic_execution: bool = False
    goto_request: NodeState | None = None
    stop_automatic_execution: bool = False
    _next_command_id: int = 0

    def command(self, channel: str, message: Any) -> int:
        """Queue a controller command; returns the command id written into it (unique per run).

        In preview mode nothing is queued, and the id is still returned so plans can name it.
        """
        self._next_command_id += 1
        if hasattr(message, "command_id"):
            message.command_id = self._next_command_id
        if hasattr(message, "utime"):
            message.utime = round(self.now_s * 1e6)
        if not self.preview:
            self.outbox.append((channel, message))
        return self._next_command_id
