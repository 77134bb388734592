"""bin/fuzz-lcm against the kinematic stack on both networks: everything stays up and counts."""

from __future__ import annotations

import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import lcm
import pytest

from lcmtypes import channels
from lcmtypes.guarded_edge import GuardedEdge

REPO = Path(__file__).resolve().parents[3]
pytestmark = pytest.mark.slow


@pytest.fixture
def env(two_networks_env: dict[str, str]) -> dict[str, str]:
    return two_networks_env


@pytest.fixture
def stack(env: dict[str, str]) -> Iterator[dict[str, subprocess.Popen[str]]]:
    processes: dict[str, subprocess.Popen[str]] = {}
    try:
        for name, args in (
            ("kinematic-robot", ["robot.kinematic.kinematic_robot_process"]),
            ("behavior", ["robot.behavior.behavior_command", "look/LookAround.json"]),
        ):
            processes[name] = subprocess.Popen(
                [sys.executable, "-m", *args],
                cwd=REPO,
                env=env,
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
                text=True,
            )
        yield processes
    finally:
        for process in processes.values():
            if process.poll() is None:
                process.terminate()
        for process in processes.values():
            try:
                process.wait(10)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()


def test_fuzzing_both_networks_kills_nothing_and_every_process_counts(
    env: dict[str, str], stack: dict[str, subprocess.Popen[str]]
) -> None:
    beats: dict[int, Any] = {}
    edge = GuardedEdge(lcm.LCM(env["LCM_DEFAULT_URL"]))
    edge.subscribe(channels.HEARTBEAT, lambda _c, beat: beats.__setitem__(beat.pid, beat))
    pids = {process.pid: name for name, process in stack.items()}

    def wait_for(condition: Any, timeout_s: float = 40.0) -> bool:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if condition():
                return True
            edge.handle_timeout(100)
        return False

    assert wait_for(lambda: set(pids) <= set(beats)), "not every process sent a heartbeat"
    fuzz = subprocess.run(
        [
            sys.executable,
            "-m",
            "robot.fuzz.fuzz_command",
            "--seconds",
            "6",
            "--rate",
            "400",
            "--seed",
            "11",
            "--url",
            env["LCM_DEFAULT_URL"],
            "--url",
            env["HUMANOID_OPERATOR_LINK_URL"],
        ],
        cwd=REPO,
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert fuzz.returncode == 0, fuzz.stderr
    assert "sent" in fuzz.stdout and "replay" in fuzz.stdout, fuzz.stdout
    beats.clear()
    assert wait_for(
        lambda: set(pids) <= set(beats) and all(beats[p].messages_rejected > 0 for p in pids)
    ), {pids[p]: (b.messages_rejected, b.rejections) for p, b in beats.items() if p in pids}
    for name, process in stack.items():
        assert process.poll() is None, f"{name} died"
    behavior = next(b for p, b in beats.items() if pids.get(p) == "behavior")
    assert "link/" in behavior.rejections  # the operator link was fuzzed too
    shown = subprocess.run(
        [
            sys.executable,
            "-m",
            "operator_ui.client.behavior_client_command",
            "--timeout",
            "20",
            "show",
        ],
        cwd=REPO,
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert shown.returncode == 0, shown.stderr
    assert "Look left" in shown.stdout
