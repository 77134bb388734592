"""The kinematic robot and a behavior host in one process, ticked in lockstep robot time."""

from __future__ import annotations

import time

import lcm

from behaviors.nodes.base.node_definition import NodeDefinition
from robot.behavior.behavior_host import BehaviorHost
from robot.behavior.root_executor import RootExecutor
from robot.kinematic.kinematic_robot import KinematicRobot
from robot.kinematic.kinematic_robot_process import KinematicRobotProcess

ROBOT_RATE_HZ = 250
SYNC_RATE_HZ = 30


class KinematicSession:
    """A tree hosted on the kinematic robot: both share an in-process LCM (``memq://``).

    Each ``step`` runs 250/30 robot ticks, then one behavior tick, so runs are repeatable and
    as fast as the host allows. The LCM edges are the real ones (``KinematicRobotProcess`` and
    ``BehaviorHost``), so what passes here passes over the network too.

    Args:
        root: the tree to run.
        automatic: start with automatic execution on.
    """

    def __init__(self, root: NodeDefinition, automatic: bool = True) -> None:
        self.lc = lcm.LCM("memq://")
        self.robot_process = KinematicRobotProcess(self.lc, rate_hz=ROBOT_RATE_HZ)
        self.robot_process.tick()
        self.robot_process.handle_pending()
        self.host = BehaviorHost(self.lc, root)
        self.host.replica.set_execution("automaticExecution", automatic)
        self.start_s = self.host.clock.now_s()
        self._ticks_per_sync = ROBOT_RATE_HZ // SYNC_RATE_HZ

    @property
    def robot(self) -> KinematicRobot:
        """The kinematic robot (its state is the ground truth of a run)."""
        return self.robot_process.robot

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

    def step(self) -> None:
        """One behavior tick after the robot ticks that precede it."""
        for _ in range(self._ticks_per_sync):
            self.robot_process.tick()
            self.robot_process.handle_pending()
        self.host.loop.sync.tick(self.host.clock.now_s(), time.monotonic(), self.host.execute)
        self.robot_process.handle_pending()

    def run(self, limit_s: float = 120.0) -> None:
        """Step until ``done`` or ``limit_s`` of robot time passed."""
        while self.elapsed_s < limit_s:
            self.step()
            if self.done:
                return
