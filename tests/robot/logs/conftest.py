"""Processes on real LCM multicast for the log tests, stopped by pid whatever happens."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from tests.lcm_multicast import multicast_url

REPO = Path(__file__).resolve().parents[3]


class Processes:
    """Starts the project's modules with one LCM URL; output goes to a file per process."""

    def __init__(self, url: str, folder: Path) -> None:
        self.url = url
        self.folder = folder
        self.started: list[subprocess.Popen[bytes]] = []

    @property
    def env(self) -> dict[str, str]:
        return {**os.environ, "LCM_DEFAULT_URL": self.url}

    def start(
        self, name: str, *command: str, env: dict[str, str] | None = None
    ) -> subprocess.Popen[bytes]:
        """``command`` is a module (``robot.sim.sim_process``) or a path to an executable;
        ``env`` adds variables to the child's environment (this process's stays as it is)."""
        argv = list(command) if "/" in command[0] else [sys.executable, "-m", *command]
        with open(self.folder / f"{name}.txt", "wb") as output:
            process = subprocess.Popen(
                argv,
                cwd=REPO,
                env={**self.env, **(env or {})},
                stdout=output,
                stderr=subprocess.STDOUT,
            )
        self.started.append(process)
        return process

    def output(self, name: str) -> str:
        return (self.folder / f"{name}.txt").read_text(errors="replace")

    def run(self, *module_and_args: str, timeout_s: float = 60) -> subprocess.CompletedProcess[str]:
        return subprocess.run(
            [sys.executable, "-m", *module_and_args],
            cwd=REPO,
            env=self.env,
            capture_output=True,
            text=True,
            timeout=timeout_s,
        )

    def stop(self, process: subprocess.Popen[bytes], sig: int = signal.SIGTERM) -> int:
        if process.poll() is None:
            process.send_signal(sig)
            try:
                process.wait(10)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()
        return process.returncode

    def stop_all(self) -> None:
        for process in reversed(self.started):
            self.stop(process)


@pytest.fixture
def processes(tmp_path: Path) -> Iterator[Processes]:
    running = Processes(multicast_url(7500 + os.getpid() % 200), tmp_path)
    try:
        yield running
    finally:
        running.stop_all()
