"""Run behaviors from the library on the kinematic robot, in one process, in robot time."""

from __future__ import annotations

import time
from dataclasses import dataclass

from behaviors.nodes.base.node_definition import NodeDefinition
from robot.demo.kinematic_session import KinematicSession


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

    The kinematic robot and the behavior host share an in-process LCM and tick in lockstep
    (``KinematicSession``), so a run is repeatable and as fast as the host allows.
    """
    session = KinematicSession(root)
    host = session.host
    start_s = time.monotonic()
    printed = 0
    while session.elapsed_s < limit_s:
        session.step()
        for now_s, event, path in host.progress[printed:]:
            if echo:
                print(f"  {now_s - session.start_s:7.2f} s  {event:<9} {path}", flush=True)
        printed = len(host.progress)
        if session.done:
            break
    executor = session.executor
    succeeded = session.succeeded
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
        robot_time_s=session.elapsed_s,
        wall_time_s=time.monotonic() - start_s,
    )
