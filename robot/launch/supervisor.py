"""What the launcher knows of each process, and what it should do next: pure, fed with time."""

from __future__ import annotations

import enum
from dataclasses import dataclass

from robot.launch.process_spec import ProcessSpec

HEALTH_NAMES = {0: "ok", 1: "degraded", 2: "failed"}


class ProcessState(enum.Enum):
    """Where a supervised process is."""

    WAITING = "waiting"  # for the processes it starts after
    STARTING = "starting"  # started, no heartbeat yet
    RUNNING = "running"  # heartbeats arrive
    STALE = "stale"  # no heartbeat for a while
    HUNG = "hung"  # stale too long: the launcher kills it, and it restarts like an exit
    RESTARTING = "restarting"  # exited; starts again after a delay
    GAVE_UP = "gave up"  # exited more often than the restart limit allows
    STOPPED = "stopped"  # stopped by the launcher


@dataclass
class Supervised:
    """One process as the supervisor sees it."""

    spec: ProcessSpec
    state: ProcessState = ProcessState.WAITING
    pid: int | None = None
    ready: bool = False
    restarts: int = 0
    restart_at_s: float | None = None
    last_heartbeat_s: float | None = None
    health: str = ""
    hung_reported: bool = False


class Supervisor:
    """Decides starts and restarts from process exits, output banners and heartbeats.

    Every method takes ``now_s`` and returns the lines to print; the launcher does the I/O.

    Args:
        specs: the set's processes.
        max_restarts: restarts allowed per process; after that it stays down, and the launcher
            says so.
        restart_delay_s: wait between an exit and the restart [s].
        stale_after_s: a running process with no heartbeat for this long is reported stale [s].
        restart_stale_after_s: one with no heartbeat for this long, though alive, is killed and
            restarted, within the same restart limit [s].
    """

    def __init__(
        self,
        specs: list[ProcessSpec],
        max_restarts: int = 3,
        restart_delay_s: float = 1.0,
        stale_after_s: float = 2.5,
        restart_stale_after_s: float = 10.0,
    ) -> None:
        if not restart_stale_after_s > stale_after_s:
            raise ValueError(
                f"the stale restart time {restart_stale_after_s} s must exceed the "
                f"{stale_after_s} s after which a process is reported stale"
            )
        self.processes = {spec.name: Supervised(spec) for spec in specs}
        self.max_restarts = max_restarts
        self.restart_delay_s = restart_delay_s
        self.stale_after_s = stale_after_s
        self.restart_stale_after_s = restart_stale_after_s
        self.stopping = False

    def due_starts(self, now_s: float) -> list[str]:
        """Processes to start now: first starts whose dependencies are ready, and restarts."""
        if self.stopping:
            return []
        due = []
        for name, process in self.processes.items():
            if process.state is ProcessState.WAITING and all(
                self.processes[other].ready for other in process.spec.after
            ):
                due.append(name)
            elif (
                process.state is ProcessState.RESTARTING
                and process.restart_at_s is not None
                and now_s >= process.restart_at_s
            ):
                due.append(name)
        return due

    def started(self, name: str, pid: int, now_s: float) -> list[str]:
        """A process was started with ``pid``."""
        process = self.processes[name]
        again = process.state is ProcessState.RESTARTING
        process.state, process.pid, process.restart_at_s = ProcessState.STARTING, pid, None
        process.last_heartbeat_s, process.health = None, ""
        process.hung_reported = False
        process.ready = process.spec.ready_banner is None
        if again:
            return [f"{name}: restarted (pid {pid}, restart {process.restarts} of "
                    f"{self.max_restarts})"]
        return [f"{name}: started (pid {pid})"]

    def output(self, name: str, line: str) -> None:
        """A line the process printed (its ready banner makes it ready)."""
        process = self.processes[name]
        banner = process.spec.ready_banner
        if banner is not None and banner in line:
            process.ready = True

    def heartbeat(
        self, pid: int, health: int, rate_hz: float, last_error: str, now_s: float
    ) -> list[str]:
        """A HEARTBEAT from ``pid``; lines when its state or health changes."""
        process = self._by_pid(pid)
        if process is None or process.state not in (
            ProcessState.STARTING,
            ProcessState.RUNNING,
            ProcessState.STALE,
        ):
            return []
        process.last_heartbeat_s = now_s
        process.hung_reported = False
        process.ready = True
        health_name = HEALTH_NAMES.get(health, f"health {health}")
        changed = process.state is not ProcessState.RUNNING or health_name != process.health
        process.state, process.health = ProcessState.RUNNING, health_name
        if not changed:
            return []  # a new error text alone is the process's own business to print
        error = f" ({last_error})" if last_error else ""
        return [f"{process.spec.name}: running, {rate_hz:.0f} Hz, {health_name}{error}"]

    def exited(self, name: str, returncode: int, now_s: float) -> list[str]:
        """A process ended; a restart is scheduled unless the limit is reached or we stop."""
        process = self.processes[name]
        how = f"killed by signal {-returncode}" if returncode < 0 else f"exit status {returncode}"
        process.pid = None
        if self.stopping:
            process.state = ProcessState.STOPPED
            return [f"{name}: stopped ({how})"]
        if process.restarts >= self.max_restarts:
            process.state = ProcessState.GAVE_UP
            return [f"{name}: exited ({how}); not restarting: it has used all "
                    f"{self.max_restarts} restarts"]
        process.restarts += 1
        process.state = ProcessState.RESTARTING
        process.restart_at_s = now_s + self.restart_delay_s
        return [f"{name}: exited ({how}); restarting in {self.restart_delay_s:g} s "
                f"(restart {process.restarts} of {self.max_restarts})"]

    def check(self, now_s: float) -> list[str]:
        """Lines for processes whose heartbeat stopped; one silent for ``restart_stale_after_s``
        becomes hung (``hung``: the launcher kills it) while it has restarts left."""
        lines = []
        for name, process in self.processes.items():
            if process.last_heartbeat_s is None or self.stopping:
                continue
            silent_s = now_s - process.last_heartbeat_s
            if process.state is ProcessState.RUNNING and silent_s > self.stale_after_s:
                process.state = ProcessState.STALE
                lines.append(f"{name}: no heartbeat for {silent_s:.1f} s (pid {process.pid} "
                             f"still runs)")
            if (
                process.state is ProcessState.STALE
                and silent_s > self.restart_stale_after_s
                and not process.hung_reported
            ):
                process.hung_reported = True
                if process.restarts >= self.max_restarts:
                    lines.append(f"{name}: no heartbeat for {silent_s:.1f} s; not restarting: "
                                 f"it has used all {self.max_restarts} restarts")
                    continue
                process.state = ProcessState.HUNG
                lines.append(f"{name}: no heartbeat for {silent_s:.1f} s though pid "
                             f"{process.pid} runs: killing it to restart it")
        return lines

    def hung(self) -> list[str]:
        """Processes to kill (their group, with SIGKILL): their exit then restarts them."""
        return [
            name
            for name, process in self.processes.items()
            if process.state is ProcessState.HUNG and process.pid is not None
        ]

    def stop(self) -> None:
        """From now on exits are stops, and nothing starts."""
        self.stopping = True

    def _by_pid(self, pid: int) -> Supervised | None:
        for process in self.processes.values():
            if process.pid == pid:
                return process
        return None
