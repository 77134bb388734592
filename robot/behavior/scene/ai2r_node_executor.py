"""Executor of the AI2RNode node type."""

from __future__ import annotations

import logging
import random
from collections import deque
from typing import Any, NamedTuple

import pinocchio as pin

from behaviors.errors import StackError
from behaviors.frames.frame_errors import FrameError
from behaviors.frames.pose3d import Pose3D
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.control.checkpoint_node_state import CheckpointNodeState
from behaviors.nodes.scene.ai2r_node_state import AI2RNodeState
from lcmtypes import ai2r_status_t, channels
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.trajectory_tracking import pose_message
from robot.behavior.node_executor import NodeExecutor

LOG = logging.getLogger(__name__)

STATUS_PERIOD_S = 0.1
"""The status goes out at 10 Hz (and at once after a command): enough for a planner."""
MAX_FAILURES = 10
"""Failures kept for the status, newest last."""
MID_FEET = "MidFeetZUp"


class Failure(NamedTuple):
    """A leaf that failed under the AI2R node.

    Attributes:
        time_s: robot time the failure was seen [s].
        node_name: the leaf's name.
        message: its last log message (why it failed).
    """

    time_s: float
    node_name: str
    message: str


class GotoRejected(StackError, ValueError):
    """A goto request that names no valid target, or asks for a negative repeat count."""


class AI2RNodeExecutor(NodeExecutor[AI2RNodeState]):
    """The tree's interface to an external reasoning module: status out, goto requests in.

    - Status (``ai2r_status_t`` on AI2R_STATUS, 10 Hz, and at once after a command, a run's
      start or end, or a new failure): the
      available behaviors (the node's children), the checkpoints under it, the behavior scene
      (each object with its pose in its parent frame and, where the frame tree can resolve it,
      in World), the robot's mid-feet pose, the last ``MAX_FAILURES`` leaf failures under it
      (name and last log message), and how the newest request went.
    - Goto requests (``ai2r_command_t`` handed over in ``ExecutionContext.ai2r_commands``): each
      target must name one of the behaviors or checkpoints; otherwise the request is rejected,
      the error (naming the target and listing the valid names) goes into the status and the
      node's log, and nothing else changes. An accepted request replaces the current one and
      starts a run: the root executor continues at the target's first leaf, clears failure
      flags and turns automatic execution on.
    - A run covers the leaves from its target to the end of the behavior holding the target.
      It ends when execution leaves that span (automatic execution then stops, unless another
      repeat is due), when a leaf fails and stops automatic execution, or at the end of the
      tree. A request may ask for ``repeat_count`` runs: they cycle through its targets, or,
      with ``randomizeGotos``, each run's target is drawn from them with a generator seeded by
      ``randomSeed`` and the request id, so a data-collection session replays exactly. An
      operator who stops automatic execution during a run cancels the remaining repeats.
    - The run of the node's last behavior ends where execution leaves the node; a tree that
      goes on after a nested AI2R node may start the next leaf before a repeat jumps back.
    """

    def __init__(self, state: AI2RNodeState) -> None:
        super().__init__(state)
        self.failures: deque[Failure] = deque(maxlen=MAX_FAILURES)
        self.repeats_remaining = 0
        self.behavior_in_progress = ""
        self.last_request_id = 0
        self.last_request_accepted = False
        self.last_request_error = ""
        self.requests_accepted = 0
        self.requests_rejected = 0
        self._failed_ids: set[int] = set()
        self._targets: list[str] = []
        self._cycle = 0
        self._rng: random.Random | None = None
        self._run_target: NodeState | None = None
        self._last_status_s: float | None = None
        self._last_summary: tuple[str, int, int] = ("", 0, 0)

    # ----------------------------------------------------------------------------- the tree

    def behaviors(self) -> list[NodeState]:
        """The node's children, the behaviors a reasoning module can run."""
        return list(self.state.children)

    def checkpoints(self) -> list[NodeState]:
        """The checkpoints under the node, depth first."""
        return [node for node in self.state.walk() if isinstance(node, CheckpointNodeState)]

    def goto_targets(self) -> dict[str, NodeState]:
        """Valid goto names and their nodes: behaviors, then checkpoints (first name wins)."""
        targets: dict[str, NodeState] = {}
        for node in (*self.behaviors(), *self.checkpoints()):
            targets.setdefault(node.name, node)
        return targets

    def _leaves(self, node: NodeState) -> list[ActionNodeState]:
        return [leaf for leaf in node.walk() if isinstance(leaf, ActionNodeState)]

    def _run_span(self, target: NodeState) -> list[ActionNodeState]:
        """The leaves of a run of ``target``: from it to the end of its behavior."""
        behavior = target
        while behavior.parent is not None and behavior.parent is not self.state:
            behavior = behavior.parent
        leaves = self._leaves(behavior)
        first = next((leaf for leaf in target.walk() if isinstance(leaf, ActionNodeState)), None)
        if first is None:
            return []
        return leaves[leaves.index(first) :]

    # ----------------------------------------------------------------------------- each tick

    def update(self, context: ExecutionContext) -> None:
        self._record_failures(context)
        answered = False
        for command in context.ai2r_commands:
            if command.ai2r_node_name and command.ai2r_node_name != self.state.name:
                continue
            self._receive(command, context)
            answered = True
        if not answered:
            self._follow_run(context)
        due = self._last_status_s is None or context.now_s - self._last_status_s >= (
            STATUS_PERIOD_S - 1e-9
        )
        summary = (self.behavior_in_progress, self.repeats_remaining, len(self.failures))
        if answered or due or summary != self._last_summary:
            self._last_status_s = context.now_s
            self._last_summary = summary
            context.outbox.append((channels.AI2R_STATUS, self.status_message(context)))

    def entry(self, leaf: NodeState, context: ExecutionContext) -> NodeState | None:
        """Where a run leaves its span: start the next repeat, or stop automatic execution."""
        target = self._run_target
        if target is None:
            return None
        span = self._run_span(target)
        if any(member is leaf for member in span):
            return None
        if any(member.is_executing for member in span):
            return None  # the run's last leaves still execute; nothing after them is waiting
        self._log_run_end(target, "completed", context)
        if self.repeats_remaining > 0:
            return self._next_run(context)
        self._end_session()
        context.stop_automatic_execution = True
        return None

    # ----------------------------------------------------------------------------- requests

    def _receive(self, command: Any, context: ExecutionContext) -> None:
        self.last_request_id = int(command.request_id)
        try:
            targets = self._validated(command)
        except GotoRejected as error:
            self.last_request_accepted = False
            self.last_request_error = str(error)
            self.requests_rejected += 1
            self.state.log("WARN", f"rejected request {command.request_id}: {error}", context.now_s)
            LOG.warning("'%s' rejected request %d: %s", self.state.name, command.request_id, error)
            return
        self.last_request_accepted = True
        self.last_request_error = ""
        self.requests_accepted += 1
        definition = self.state.definition
        self._targets = targets
        self._cycle = 0
        self._rng = (
            random.Random(f"{int(definition.random_seed)}/{int(command.request_id)}")
            if definition.randomize_gotos
            else None
        )
        self.repeats_remaining = max(1, int(command.repeat_count))
        self.state.goto_request_count = int(self.state.goto_request_count) + 1
        self._request_run(context)

    def _validated(self, command: Any) -> list[str]:
        targets = [str(name) for name in command.targets]
        if not targets:
            raise GotoRejected(f"no target given; valid targets: {self._valid_names()}")
        if int(command.repeat_count) < 0:
            raise GotoRejected(f"repeat count {command.repeat_count} is negative")
        known = self.goto_targets()
        for name in targets:
            if name not in known:
                raise GotoRejected(f"unknown goto target '{name}'; valid: {self._valid_names()}")
            if not self._run_span(known[name]):
                raise GotoRejected(f"goto target '{name}' has no leaves to run")
        return targets

    def _valid_names(self) -> str:
        return ", ".join(self.goto_targets()) or "none (the AI2R node has no children)"

    def _next_run(self, context: ExecutionContext) -> NodeState:
        """Take one repeat: pick its target and note it as the run in progress."""
        if self._rng is not None:
            name = self._rng.choice(self._targets)
        else:
            name = self._targets[self._cycle % len(self._targets)]
        self._cycle += 1
        self.repeats_remaining -= 1
        target = self.goto_targets()[name]
        self._run_target = target
        self.behavior_in_progress = name
        self.state.last_goto_request = name
        self.state.log(
            "INFO", f"going to '{name}' ({self.repeats_remaining} repeats left)", context.now_s
        )
        return target

    def _follow_run(self, context: ExecutionContext) -> None:
        """Between runs that ended without leaving the span: failures, the tree's end, a stop."""
        target = self._run_target
        if target is None:
            return
        if target.id not in {node.id for node in self.state.walk()}:
            self.state.log("WARN", f"'{target.name}' left the tree; run abandoned", context.now_s)
            self._end_session()
            return
        span = self._run_span(target)
        if any(leaf.is_executing for leaf in span):
            return
        below = context.next_leaf is not None and any(
            node is context.next_leaf for node in self.state.walk()
        )
        if context.automatic_execution and below:
            return  # still running: entry() sees the run leave its span
        failed = not context.automatic_execution and any(leaf.has_failed for leaf in span)
        if not context.automatic_execution and not failed:
            if self.repeats_remaining:
                self.state.log(
                    "INFO",
                    f"automatic execution was stopped: {self.repeats_remaining} repeats cancelled",
                    context.now_s,
                )
            self._end_session()
            return
        self._log_run_end(target, "failed" if failed else "completed", context)
        if self.repeats_remaining > 0:
            self._request_run(context)
        else:
            self._end_session()

    def _request_run(self, context: ExecutionContext) -> None:
        context.goto_request = self._next_run(context)
        # the root executor clears failure flags on the request: a leaf failing again is new
        self._failed_ids.clear()

    def _log_run_end(self, target: NodeState, outcome: str, context: ExecutionContext) -> None:
        self.state.log("INFO", f"run of '{target.name}' {outcome}", context.now_s)

    def _end_session(self) -> None:
        self._run_target = None
        self.behavior_in_progress = ""
        self.repeats_remaining = 0

    def _record_failures(self, context: ExecutionContext) -> None:
        failed = {leaf.id: leaf for leaf in self._leaves(self.state) if leaf.has_failed}
        for leaf_id, leaf in failed.items():
            if leaf_id not in self._failed_ids:
                logs = leaf.recent_log_messages
                message = str(logs[-1]["message"]) if logs else "failed, with no log message"
                self.failures.append(Failure(context.now_s, leaf.name, message))
        self._failed_ids = set(failed)

    # ----------------------------------------------------------------------------- status

    def status_message(self, context: ExecutionContext) -> Any:
        """The ``ai2r_status_t`` of now."""
        message = ai2r_status_t()
        message.utime = round(context.now_s * 1e6)
        message.node_id = self.state.id
        message.node_name = self.state.name
        message.available_behaviors = [node.name for node in self.behaviors()]
        message.num_behaviors = len(message.available_behaviors)
        message.checkpoints = [node.name for node in self.checkpoints()]
        message.num_checkpoints = len(message.checkpoints)
        self._fill_scene(message, context)
        message.failed_nodes = [failure.node_name for failure in self.failures]
        message.failure_messages = [failure.message for failure in self.failures]
        message.failure_times_s = [failure.time_s for failure in self.failures]
        message.num_failures = len(self.failures)
        message.behavior_in_progress = self.behavior_in_progress
        message.repeats_remaining = self.repeats_remaining
        message.last_request_id = self.last_request_id
        message.last_request_accepted = self.last_request_accepted
        message.last_request_error = self.last_request_error
        message.requests_accepted = self.requests_accepted
        message.requests_rejected = self.requests_rejected
        return message

    @staticmethod
    def _fill_scene(message: Any, context: ExecutionContext) -> None:
        objects = dict(sorted(context.scene.objects.items())) if context.scene is not None else {}
        message.num_objects = len(objects)
        message.object_names = list(objects)
        message.object_types = [str(item.object_type) for item in objects.values()]
        message.object_established = [bool(item.is_established) for item in objects.values()]
        message.object_parent_frames = [str(item.parent_frame_name) for item in objects.values()]
        message.object_poses = []
        message.object_in_world_known = []
        message.object_poses_in_world = []
        for item in objects.values():
            pose = Pose3D.from_record(item.pose)
            message.object_poses.append(pose_message(pose.to_se3()))
            try:
                in_world = context.frames.resolve(pose, str(item.parent_frame_name))
                known = True
            except FrameError:
                in_world, known = pin.SE3.Identity(), False
            message.object_in_world_known.append(known)
            message.object_poses_in_world.append(pose_message(in_world))
        message.robot_pose_known = context.frames.has(MID_FEET)
        mid_feet = (
            context.frames.pose_in_world(MID_FEET)
            if message.robot_pose_known
            else pin.SE3.Identity()
        )
        message.robot_mid_feet_in_world = pose_message(mid_feet)
