"""The LCM and process edge of bin/launch: children, their output, heartbeats and signals."""

from __future__ import annotations

import os
import queue
import signal
import socket
import subprocess
import threading
import time
from collections.abc import Callable
from typing import IO, Any

from lcmtypes import channels
from lcmtypes.guarded_edge import GuardedEdge
from robot.launch.process_spec import ProcessSpec
from robot.launch.supervisor import Supervisor
from robot.process.child_process import die_with_parent

FIRST_STOP_S = 2.5
"""After SIGTERM, how long the processes (all but the recorder) get before the recorder stops."""
STOP_DEADLINE_S = 4.0
"""After SIGTERM, when every process group left gets SIGKILL (the promise is: all gone in 5 s)."""


class Launcher:
    """Starts a set's processes, each in its own process group, and supervises them.

    Every child's output is printed with its name in front. On ``stop`` (Ctrl-C, SIGTERM),
    every process group gets SIGTERM (the recorder last, so it logs the shutdown) and any group
    left after ``STOP_DEADLINE_S`` gets SIGKILL, which also ends the children a process
    started. A child also gets SIGTERM from the kernel if the launcher itself dies. A child the
    supervisor finds hung (alive, but its heartbeat stopped) gets SIGKILL on its group, and its
    exit restarts it.

    Args:
        lc: the LCM handle the heartbeats come in on.
        supervisor: the set's supervisor.
        env: the children's environment.
        print_line: where the launcher's lines go.
        monotonic: the clock [s].
    """

    def __init__(
        self,
        lc: Any,
        supervisor: Supervisor,
        env: dict[str, str],
        print_line: Callable[[str], None] = lambda line: print(line, flush=True),
        monotonic: Callable[[], float] = time.monotonic,
    ) -> None:
        self.lc = GuardedEdge.of(lc)
        self.supervisor = supervisor
        self.env = env
        self.print_line = print_line
        self.monotonic = monotonic
        self.children: dict[str, subprocess.Popen[bytes]] = {}
        self._readers: dict[str, threading.Thread] = {}
        self.groups: set[int] = set()
        self._output: queue.Queue[tuple[str, str]] = queue.Queue()
        self._stopping = False
        self._hostname = socket.gethostname()
        self._subscription = self.lc.subscribe(channels.HEARTBEAT, self._on_heartbeat)

    def stop(self) -> None:
        """Ask ``run`` to stop everything (safe from a signal handler)."""
        self._stopping = True

    def run(self) -> None:
        """Supervise until ``stop``, then stop every process."""
        try:
            while not self._stopping:
                now_s = self.monotonic()
                for name in self.supervisor.due_starts(now_s):
                    self._start(self.supervisor.processes[name].spec, now_s)
                try:
                    self.lc.handle_timeout(100)
                except OSError:
                    pass  # a signal interrupted the wait
                self._drain_output()
                now_s = self.monotonic()
                for name, child in list(self.children.items()):
                    if child.poll() is not None:
                        self._ended(name)
                self._say(self.supervisor.check(now_s))
                self._signal(self.supervisor.hung(), signal.SIGKILL)
        finally:
            self._shutdown()
            self.lc.unsubscribe(self._subscription)

    def _start(self, spec: ProcessSpec, now_s: float) -> None:
        child = subprocess.Popen(
            spec.argv,
            env=self.env,
            stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            start_new_session=True,  # its own group: stopping it reaches its children too
            preexec_fn=die_with_parent,
        )
        self.children[spec.name] = child
        self.groups.add(child.pid)
        assert child.stdout is not None
        reader = self._readers[spec.name] = threading.Thread(
            target=self._read_output, args=(spec.name, child.stdout), daemon=True
        )
        reader.start()
        self._say(self.supervisor.started(spec.name, child.pid, now_s))

    def _read_output(self, name: str, stream: IO[bytes]) -> None:
        for raw in stream:
            self._output.put((name, raw.decode(errors="replace").rstrip("\n")))

    def _drain_output(self) -> None:
        while True:
            try:
                name, line = self._output.get_nowait()
            except queue.Empty:
                return
            self.supervisor.output(name, line)
            self.print_line(f"[{name}] {line}")

    def _on_heartbeat(self, channel: str, message: Any) -> None:
        if message.hostname != self._hostname:
            return
        self._say(
            self.supervisor.heartbeat(
                message.pid, message.health, message.rate_hz, message.last_error, self.monotonic()
            )
        )

    def _say(self, lines: list[str]) -> None:
        for line in lines:
            self.print_line(f"launch: {line}")

    def _shutdown(self) -> None:
        self.supervisor.stop()
        started_s = self.monotonic()
        last = {spec.name for spec in self._specs() if spec.stop_last}
        first = [name for name in self.children if name not in last]
        self._signal(first, signal.SIGTERM)
        self._wait(first, started_s + FIRST_STOP_S)
        self._signal([name for name in self.children if name in last], signal.SIGTERM)
        self._wait(list(self.children), started_s + STOP_DEADLINE_S)
        for group in self.groups:  # whatever is left, children of children included
            try:
                os.killpg(group, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
        for name, child in list(self.children.items()):
            child.wait()
            self._ended(name)
        self.print_line(f"launch: everything stopped in {self.monotonic() - started_s:.1f} s")

    def _specs(self) -> list[ProcessSpec]:
        return [process.spec for process in self.supervisor.processes.values()]

    def _signal(self, names: list[str], sig: int) -> None:
        for name in names:
            try:
                os.killpg(self.children[name].pid, sig)
            except (ProcessLookupError, PermissionError):
                pass

    def _wait(self, names: list[str], deadline_s: float) -> None:
        for name in names:
            child = self.children.get(name)
            if child is None:
                continue
            try:
                child.wait(max(0.0, deadline_s - self.monotonic()))
            except subprocess.TimeoutExpired:
                continue
            self._ended(name)

    def _ended(self, name: str) -> None:
        """Report an exited child after the last of its output."""
        child = self.children.pop(name)
        self._readers.pop(name).join(timeout=0.2)  # a grandchild may hold the pipe
        self._drain_output()
        self._say(self.supervisor.exited(name, child.returncode, self.monotonic()))
