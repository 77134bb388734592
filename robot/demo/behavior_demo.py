"""Run behaviors from the library on a robot session, in one process, in robot time."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

from behaviors.nodes.base.node_definition import NodeDefinition
from robot.demo.kinematic_session import KinematicSession
from robot.demo.robot_session import RobotSession

SessionFactory = Callable[[NodeDefinition], RobotSession]


@dataclass
class DemoRun:
    """How one behavior went.

    Attributes:
        name: the behavior's library name.
        robot: the session's kind (``kinematic`` or ``dynamic``).
        succeeded: every leaf ran, and no failure stopped execution (failures a fallback
            caught are part of the plan).
        leaves: how many leaves the tree has.
        started: leaf starts (a leaf started twice by a loop counts twice).
        failures: a line per failed leaf, with its last log message.
        timed_out: the run was still going when its robot-time limit ended it.
        robot_time_s: robot time the run took [s].
        wall_time_s: host time it took [s], after the session was set up.
        setup_time_s: host time setting up the session took (models, settling) [s].
        diagnostics: what the robot reported about its health (controller mode, refusals).
    """

    name: str
    robot: str
    succeeded: bool
    leaves: int
    started: int
    failures: list[str]
    timed_out: bool
    robot_time_s: float
    wall_time_s: float
    setup_time_s: float = 0.0
    diagnostics: list[str] = field(default_factory=list)

    @property
    def real_time_factor(self) -> float:
        """Robot seconds per host second [-]."""
        return self.robot_time_s / self.wall_time_s if self.wall_time_s > 0.0 else 0.0


def run_behavior(
    root: NodeDefinition,
    limit_s: float = 120.0,
    echo: bool = True,
    session_factory: SessionFactory = KinematicSession,
    watch: Callable[[RobotSession], None] | None = None,
) -> DemoRun:
    """Run one tree with automatic execution until it finishes, fails, or ``limit_s`` passes.

    The robot and the behavior host share an in-process LCM and tick in lockstep (a
    ``RobotSession``: the kinematic robot by default, or ``DynamicSession``), so a run is
    repeatable and as fast as the host allows.

    Args:
        root: the tree.
        limit_s: robot time the run may take [s].
        echo: print each leaf's progress as it happens.
        session_factory: builds the session hosting ``root``.
        watch: called with the session after every step (e.g. to record ground truth).
    """
    setup_start_s = time.monotonic()
    session = session_factory(root)
    start_s = time.monotonic()
    host = session.host
    printed = 0
    while session.elapsed_s < limit_s:
        session.step()
        if watch is not None:
            watch(session)
        for now_s, event, path in host.progress[printed:]:
            if echo:
                print(f"  {now_s - session.start_s:7.2f} s  {event:<9} {path}", flush=True)
        printed = len(host.progress)
        if session.done:
            break
    executor = session.executor
    succeeded = session.succeeded
    failures = (
        [] if succeeded else [f"{name}: {reason}" for name, reason in session.failures().items()]
    )
    return DemoRun(
        name=str(root.name),
        robot=session.kind,
        succeeded=succeeded,
        leaves=len(executor.leaves) if executor else 0,
        started=sum(1 for _, event, _ in host.progress if event == "started"),
        failures=failures,
        timed_out=not session.done,
        robot_time_s=session.elapsed_s,
        wall_time_s=time.monotonic() - start_s,
        setup_time_s=start_s - setup_start_s,
        diagnostics=session.diagnostics(),
    )
