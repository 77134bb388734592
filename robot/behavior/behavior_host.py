"""The robot's behavior process: hosts the robot replica of a tree and keeps it in sync."""

from __future__ import annotations

import json
import logging
import time
from typing import IO, Any

from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.sync.replica_link import ReplicaLink
from behaviors.sync.replica_loop import SYNC_RATE_HZ, ReplicaLoop
from behaviors.sync.scene_replica import SceneReplica
from behaviors.sync.tree_replica import TreeReplica
from lcmtypes.guarded_edge import GuardedEdge
from lcmtypes.heartbeat_publisher import HeartbeatPublisher
from robot.behavior.ai2r_command_inbox import AI2RCommandInbox
from robot.behavior.controller_feedback import ControllerFeedback
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.perception_feed import PerceptionFeed
from robot.behavior.root_executor import RootExecutor
from robot.bridge.operator_bridge import OperatorBridge
from robot.model.robot_description import load_robot_description
from robot.model.robot_frames import RobotFrames, from_state_message
from robot.process.robot_clock import RobotClock

LOG = logging.getLogger(__name__)


class BehaviorHost:
    """The robot replica: it owns execution, so it runs with or without any operator.

    Each tick merges what operators sent, runs the tree (``RootExecutor``), and publishes the
    tree and the behavior scene. AI2R nodes take goto requests from AI2R_COMMAND and publish
    their status through the outbox. Leaf types whose executor is not built yet fail when
    started, saying so. Perception's detections become persistent objects in the scene
    (``PerceptionFeed``); scene actions derive door panels, door frames and tables from them.
    An object an operator deletes leaves the scene when its request is merged, and its frame
    leaves the frame tree on the next tick.
    Every subscription goes through one guarded edge, whose drop counts the heartbeat reports.

    Args:
        lc: the LCM handle of the robot's network (or the process's guarded edge).
        root: the tree to host.
        rate_hz: sync rate.
        bridge: the operator link bridge, served by the same loop; None: operators must be on
            the robot's network (tests, in-process sessions).
        event_log: where each leaf event also goes as one JSON line (robot time, event, the
            leaf's path, and a failed leaf's last log message), for harnesses and logs; also
            ``finished`` (every leaf ran) and ``stopped`` (a failure ended automatic execution);
            each leaf event names the leaf's type (``GotoNodeDefinition``, ...); and ``log``,
            each message any node logs (its level and text), such as what a door traversal
            perceived and which branch it takes.
        automatic_after_s: turn automatic execution on once robot time (from ROBOT_STATE)
            reaches this [s]; None leaves it to operators.
    """

    def __init__(
        self,
        lc: Any,
        root: NodeDefinition,
        rate_hz: float = SYNC_RATE_HZ,
        bridge: OperatorBridge | None = None,
        event_log: IO[str] | None = None,
        automatic_after_s: float | None = None,
    ) -> None:
        self.edge = GuardedEdge.of(lc)
        self.clock = RobotClock(self.edge)
        self.replica = TreeReplica(ReplicaRole.ROBOT, now_s=self.clock.now_s())
        self.replica.replace_root(root)
        self.scene = SceneReplica(self.replica)
        self.link = ReplicaLink(self.edge, self.replica, self.clock.now_s, self.scene)
        self.bridge = bridge
        if bridge is not None:
            self.edge.publish_hooks.append(bridge.forward_own)
        self.loop = ReplicaLoop(
            self.link,
            agreed_clock=self.clock.now_s,
            local_work=self.execute,
            also_handle=[bridge.link.lc] if bridge is not None else None,
        )
        self.executor: RootExecutor | None = None
        self.context = ExecutionContext(scene=self.scene)
        self.robot_frames = RobotFrames(load_robot_description())
        self.feedback = ControllerFeedback(self.edge, on_state=self._update_frames)
        self.ai2r_inbox = AI2RCommandInbox(self.edge)
        self.perception = PerceptionFeed(self.edge)
        self.progress: list[tuple[float, str, str]] = []
        self.heartbeat = HeartbeatPublisher(self.edge, "behavior", rate_hz)
        self.event_log = event_log
        self.automatic_after_s = automatic_after_s
        self._was_automatic = False
        self._finished_logged = False
        self._logged: dict[int, tuple[Any, ...]] = {}
        self.stopped = False

    def _update_frames(self, state: Any) -> None:
        pelvis_in_world, joints = from_state_message(state)
        self.robot_frames.update(self.context.frames, pelvis_in_world, joints)

    def execute(self, replica: TreeReplica) -> None:
        """The local work of a tick: run the tree (a new executor when the tree is replaced)."""
        self._remove_deleted_objects()
        tree = replica.tree
        if tree is None:
            return
        if self.executor is None or self.executor.tree is not tree:
            self.executor = RootExecutor(tree, replica.control)
        self.context.now_s = replica.now_s
        if (
            self.automatic_after_s is not None
            and self.clock.from_robot_state
            and replica.now_s >= self.automatic_after_s
        ):
            replica.set_execution("automaticExecution", True)
            self.automatic_after_s = None
        self.context.preview = bool(replica.control.preview_mode)
        self.feedback.fill(self.context)
        self.perception.fill(self.context)
        self.ai2r_inbox.fill(self.context)
        self.executor.tick(self.context)
        for channel, message in self.context.outbox:
            self.edge.publish(channel, message)
        self.context.outbox.clear()
        for event, leaf in self.executor.events:
            path = tree.path_of(leaf) if leaf.id in tree else leaf.name
            self.progress.append((replica.now_s, event, path))
            LOG.info("%s %s", event, path)
            message = ""
            if event == "failed" and leaf.recent_log_messages:
                message = str(leaf.recent_log_messages[-1]["message"])
                LOG.info("  %s", message)
            record = {
                "time_s": replica.now_s,
                "event": event,
                "path": path,
                "type": type(leaf.definition).__name__,
            }
            if message:
                record["message"] = message
            self._log_event(record)
        self.executor.events.clear()
        if self.event_log is not None:
            self._log_node_messages(tree)
        automatic = bool(replica.control.automatic_execution)
        if self.executor.finished and not self._finished_logged:
            self._finished_logged = True
            self._log_event({"time_s": replica.now_s, "event": "finished", "path": "/"})
        elif self._was_automatic and not automatic and not self.executor.finished:
            self._log_event({"time_s": replica.now_s, "event": "stopped", "path": "/"})
        self._was_automatic = automatic

    def replace_tree(self, root: NodeDefinition) -> None:
        """Host another tree from the next tick on, as an operator's load would, from its first
        leaf, with its progress and events counted afresh (what ran before is not stopped)."""
        self.replica.replace_root(root)
        self.replica.set_execution("nextExecutionIndex", 0)
        self.progress.clear()
        self._finished_logged = False
        self._was_automatic = False

    def _remove_deleted_objects(self) -> None:
        """The frames of scene objects an operator had deleted go with them."""
        for name, writer_id in self.scene.deleted_on_request:
            if self.context.frames.has(name):
                self.context.frames.remove(name, recursive=True)
            LOG.info("scene object %s deleted at the request of operator %016x", name, writer_id)
        self.scene.deleted_on_request.clear()

    def _log_node_messages(self, tree: Any) -> None:
        """The messages nodes logged since the last tick, as ``log`` events."""
        for node in tree:
            messages = node.recent_log_messages
            seen = self._logged.get(node.id, ())
            if messages is seen:
                continue
            self._logged[node.id] = messages
            for entry in messages:
                if entry not in seen:
                    self._log_event(
                        {
                            "time_s": entry["timeS"],
                            "event": "log",
                            "path": tree.path_of(node),
                            "name": node.name,
                            "level": entry["level"],
                            "message": entry["message"],
                        }
                    )

    def _log_event(self, record: dict[str, Any]) -> None:
        if self.event_log is not None:
            self.event_log.write(json.dumps(record) + "\n")
            self.event_log.flush()

    def stop(self) -> None:
        """Make ``run`` return after the current tick."""
        self.stopped = True

    def run(self, duration_s: float | None = None) -> None:
        """Tick until stopped (or for ``duration_s`` of host time)."""
        end_s = None if duration_s is None else time.monotonic() + duration_s
        LOG.info(
            "hosting '%s' (%d nodes) as replica %d",
            self.replica.tree.root.name if self.replica.tree else "",
            len(self.replica.tree or ()),
            self.replica.id,
        )
        while not self.stopped and (end_s is None or time.monotonic() < end_s):
            snapshot = self.loop.step()
            self.heartbeat.iteration(time.monotonic(), snapshot.utime)
            if self.bridge is not None:
                self.bridge.publish_status_if_due(snapshot.utime)
