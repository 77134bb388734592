"""Run behaviors from the library on the kinematic robot, in one process, in robot time."""

from __future__ import annotations

import time
from dataclasses import dataclass

import lcm

from behaviors.nodes.base.node_definition import NodeDefinition
from robot.behavior.behavior_host import BehaviorHost
from robot.kinematic.kinematic_robot_process import KinematicRobotProcess

ROBOT_RATE_HZ = 250
SYNC_RATE_HZ = 30


@dataclass
class DemoRun:
    """How one behavior went.

    Attributes:
        name: the behavior's library name.
        succeeded: every leaf ran, and no failure stopped execution (failures a fallback
            caught are part of the plan).
        leaves: how many leaves the tree has.
        started: leaf starts (a leaf started twice by a loop counts twice).
        failures: the failure lines, with each failed leaf's last log message.
        robot_time_s: robot time the run took [s].
        wall_time_s: host time it took [s].
    """

    name: str
    succeeded: bool
    leaves: int
    started: int
    failures: list[str]
    robot_time_s: float
    wall_time_s: float


def run_behavior(root: NodeDefinition, limit_s: float = 120.0, echo: bool = True) -> DemoRun:
    """Run one tree with automatic execution until it finishes, fails, or ``limit_s`` passes.

    The kinematic robot and the behavior host share an in-process LCM (``memq://``) and tick in
    lockstep: 250 robot ticks a second, a behavior tick every 1/30 s of robot time, so a run is
    repeatable and as fast as the host allows.
    """
    lc = lcm.LCM("memq://")
    robot = KinematicRobotProcess(lc, rate_hz=ROBOT_RATE_HZ)
    robot.tick()
    robot.handle_pending()
    host = BehaviorHost(lc, root)
    host.replica.set_execution("automaticExecution", True)
    ticks_per_sync = ROBOT_RATE_HZ // SYNC_RATE_HZ
    start_s = time.monotonic()
    robot_start_s = host.clock.now_s()
    printed = 0
    executor = None
    while host.clock.now_s() - robot_start_s < limit_s:
        for _ in range(ticks_per_sync):
            robot.tick()
            robot.handle_pending()
        host.loop.sync.tick(host.clock.now_s(), time.monotonic(), host.execute)
        robot.handle_pending()
        executor = host.executor
        for now_s, event, path in host.progress[printed:]:
            if echo:
                print(f"  {now_s - robot_start_s:7.2f} s  {event:<9} {path}", flush=True)
        printed = len(host.progress)
        if executor is not None and (
            executor.finished or not host.replica.control.automatic_execution
        ):
            break
    succeeded = bool(executor and executor.finished and host.replica.control.automatic_execution)
    failures = []
    for leaf in executor.leaves if executor and not succeeded else ():
        if leaf.has_failed:
            reason = leaf.recent_log_messages[-1]["message"] if leaf.recent_log_messages else ""
            failures.append(f"{leaf.name}: {reason}")
    return DemoRun(
        name=str(root.name),
        succeeded=succeeded,
        leaves=len(executor.leaves) if executor else 0,
        started=sum(1 for _, event, _ in host.progress if event == "started"),
        failures=failures,
        robot_time_s=host.clock.now_s() - robot_start_s,
        wall_time_s=time.monotonic() - start_s,
    )
