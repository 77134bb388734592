"""The base of in-process robot sessions: a behavior host ticked in lockstep with a robot."""

from __future__ import annotations

import abc
import time
from typing import Any, ClassVar

import pinocchio as pin

from behaviors.nodes.base.node_definition import NodeDefinition
from robot.behavior.behavior_host import BehaviorHost
from robot.behavior.root_executor import RootExecutor


class RobotSession(abc.ABC):
    """A tree hosted on a simulated robot, all on one in-process LCM handle (``memq://``).

    A subclass builds the robot's processes on ``lc`` before calling this constructor, which
    makes the host and then has the robot publish its first ROBOT_STATE (``prime``), so the
    host's clock is robot time (the ROBOT_STATE utime, as over the network) from its first
    tick and ``start_s`` is robot time too. Each ``step`` runs the robot ticks up to the next
    behavior tick (``advance_robot``), the behavior tick, and delivers what it sent. The LCM
    edges are the real ones, so what passes here passes over the network too.

    Args:
        lc: the session's LCM handle, with the robot's processes on it.
        root: the tree to run.
        automatic: start with automatic execution on.
    """

    #: what the robot is, for output ("kinematic", "dynamic")
    kind: ClassVar[str] = ""
    #: one line saying what runs, for output
    description: ClassVar[str] = ""

    def __init__(self, lc: Any, root: NodeDefinition, automatic: bool = True) -> None:
        self.lc = lc
        self.host = BehaviorHost(lc, root)
        self.host.replica.set_execution("automaticExecution", automatic)
        self.prime()
        self.handle_pending()
        if not self.host.clock.from_robot_state:
            raise RuntimeError(f"the {self.kind} robot published no ROBOT_STATE when primed")
        self.start_s = self.host.clock.now_s()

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
        self.host.loop.sync.tick(self.host.clock.now_s(), time.monotonic(), self.host.execute)
        self.handle_pending()

    def run(self, limit_s: float = 120.0) -> None:
        """Step until ``done`` or ``limit_s`` of robot time passed."""
        while self.elapsed_s < limit_s:
            self.step()
            if self.done:
                return
