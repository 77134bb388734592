"""The base of in-process robot sessions: a behavior host ticked in lockstep with a robot."""

from __future__ import annotations

import abc
import select
import time
from typing import Any, ClassVar, NamedTuple

import pinocchio as pin

from behaviors.nodes.base.node_definition import NodeDefinition
from lcmtypes.connection import open_lcm
from lcmtypes.guarded_edge import GuardedEdge
from robot.behavior.behavior_host import BehaviorHost
from robot.behavior.root_executor import RootExecutor
from robot.bridge.operator_bridge import OperatorBridge


class OperatorLink(NamedTuple):
    """Where a session meets operators: the operator link's URL and the key they sign with."""

    url: str
    key: bytes


class RobotSession(abc.ABC):
    """A tree hosted on a simulated robot, all on one in-process LCM handle (``memq://``).

    A subclass builds the robot's processes on ``lc`` before calling this constructor, which
    makes the host and then has the robot publish its first ROBOT_STATE (``prime``), so the
    host's clock is robot time (the ROBOT_STATE utime, as over the network) from its first
    tick and ``start_s`` is robot time too. Each ``step`` runs the robot ticks up to the next
    behavior tick (``advance_robot``), the behavior tick, and delivers what it sent. The LCM
    edges are the real ones, so what passes here passes over the network too.

    With an ``operator_link`` the host gets the operator bridge, as ``bin/behavior`` has it, on
    a link handle of the session's own, and the session runs in real time (robot time never
    ahead of the host's clock) so that a person can follow it in the operator app; each step
    then also serves the link and publishes the behavior heartbeat and the bridge's status.

    Args:
        lc: the session's LCM handle, with the robot's processes on it.
        root: the tree to run.
        automatic: start with automatic execution on.
        operator_link: bridge the session to operators there; None: no operators (as fast as
            the host allows).
    """

    #: what the robot is, for output ("kinematic", "dynamic")
    kind: ClassVar[str] = ""
    #: one line saying what runs, for output
    description: ClassVar[str] = ""

    def __init__(
        self,
        lc: Any,
        root: NodeDefinition,
        automatic: bool = True,
        operator_link: OperatorLink | None = None,
    ) -> None:
        self.lc = lc
        self.bridge: OperatorBridge | None = None
        if operator_link is not None:
            edge = GuardedEdge(lc)
            self.bridge = OperatorBridge.on_link(
                edge, open_lcm(operator_link.url), operator_link.key
            )
            lc = edge
        self.host = BehaviorHost(lc, root, bridge=self.bridge)
        self.host.replica.set_execution("automaticExecution", automatic)
        self.prime()
        self.handle_pending()
        if not self.host.clock.from_robot_state:
            raise RuntimeError(f"the {self.kind} robot published no ROBOT_STATE when primed")
        self.start_s = self.host.clock.now_s()
        self._host_start_s = time.monotonic()

    @abc.abstractmethod
    def prime(self) -> None:
        """Runs the robot ticks before the first behavior tick (one at least)."""

    @abc.abstractmethod
    def advance_robot(self) -> None:
        """Runs the robot ticks that precede the next behavior tick."""

    @abc.abstractmethod
    def true_frame_pose_in_world(self, name: str) -> pin.SE3:
        """Where a robot frame (``LeftSole``, ``MidFeetZUp``, ...) really is: ground truth."""

    @property
    @abc.abstractmethod
    def commands_rejected(self) -> int:
        """Commands the robot (the controller) refused so far."""

    def diagnostics(self) -> list[str]:
        """Lines on the robot's health worth printing after a run (none by default)."""
        return []

    @property
    def executor(self) -> RootExecutor | None:
        """The host's root executor, once the first behavior tick made it."""
        return self.host.executor

    @property
    def elapsed_s(self) -> float:
        """Robot time since the session started [s]."""
        return self.host.clock.now_s() - self.start_s

    @property
    def done(self) -> bool:
        """Every leaf ran, or automatic execution stopped (a failure, or by request)."""
        executor = self.executor
        return executor is not None and (
            executor.finished or not self.host.replica.control.automatic_execution
        )

    @property
    def succeeded(self) -> bool:
        """Every leaf ran and no failure stopped automatic execution."""
        executor = self.executor
        return bool(
            executor and executor.finished and self.host.replica.control.automatic_execution
        )

    def failures(self) -> dict[str, str]:
        """Each failed leaf's name and its last log message."""
        executor = self.executor
        return {
            leaf.name: leaf.recent_log_messages[-1]["message"] if leaf.recent_log_messages else ""
            for leaf in (executor.leaves if executor else ())
            if leaf.has_failed
        }

    def handle_pending(self) -> int:
        """Handles every message already queued on the session's LCM; returns how many."""
        handled = 0
        while self.lc.handle_timeout(0) > 0:
            handled += 1
        return handled

    def step(self) -> None:
        """One behavior tick after the robot ticks that precede it."""
        self.advance_robot()
        if self.bridge is not None:
            self._serve_link()
        snapshot = self.host.loop.sync.tick(
            self.host.clock.now_s(), time.monotonic(), self.host.execute
        )
        self.handle_pending()
        if self.bridge is not None:
            self.host.heartbeat.iteration(time.monotonic(), snapshot.utime)
            self.bridge.publish_status_if_due(snapshot.utime)

    def _serve_link(self) -> None:
        """Take what operators sent, waiting while robot time is ahead of the host's clock."""
        assert self.bridge is not None
        link = self.bridge.link.lc
        while True:
            ahead_s = self.elapsed_s - (time.monotonic() - self._host_start_s)
            if ahead_s <= 0.0:
                break
            ready, _, _ = select.select([link], [], [], ahead_s)
            if ready:
                link.handle_timeout(0)
        while link.handle_timeout(0) > 0:
            pass
        self.handle_pending()

    def load(self, root: NodeDefinition, automatic: bool = True) -> None:
        """Run another tree on this robot from where it stands; robot and session time restart."""
        self.host.replace_tree(root)
        self.host.replica.set_execution("automaticExecution", automatic)
        self.start_s = self.host.clock.now_s()
        self._host_start_s = time.monotonic()

    def wait_for_operator(self, timeout_s: float) -> bool:
        """Tick with execution held until the bridge accepts an operator; False on timeout.

        Robot and session time start again afterwards, so a run's limit excludes the wait.
        """
        assert self.bridge is not None, "a session without an operator link has no operators"
        automatic = bool(self.host.replica.control.automatic_execution)
        self.host.replica.set_execution("automaticExecution", False)
        deadline_s = time.monotonic() + timeout_s
        while not self.bridge.accepted_senders and time.monotonic() < deadline_s:
            self.step()
        self.host.replica.set_execution("automaticExecution", automatic)
        self.start_s = self.host.clock.now_s()
        self._host_start_s = time.monotonic()
        return bool(self.bridge.accepted_senders)

    def run(self, limit_s: float = 120.0) -> None:
        """Step until ``done`` or ``limit_s`` of robot time passed."""
        while self.elapsed_s < limit_s:
            self.step()
            if self.done:
                return
