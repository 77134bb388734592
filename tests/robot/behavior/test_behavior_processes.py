"""bin/behavior and bin/behavior-client as separate processes over real LCM multicast."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import lcm
import pytest

from lcmtypes import channels, heartbeat_t
from tests.lcm_multicast import multicast_url

REPO = Path(__file__).resolve().parents[3]
pytestmark = pytest.mark.slow


@pytest.fixture
def url() -> str:
    return multicast_url(7700 + os.getpid() % 200)


def start(url: str, module: str, *args: str) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-m", module, *args],
        cwd=REPO,
        env={**os.environ, "LCM_DEFAULT_URL": url},
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )


def client(url: str, *args: str, timeout_s: float = 60) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "operator_ui.client.behavior_client_command", *args],
        cwd=REPO,
        env={**os.environ, "LCM_DEFAULT_URL": url},
        capture_output=True,
        text=True,
        timeout=timeout_s,
    )


def stop(process: subprocess.Popen[str]) -> str:
    if process.poll() is None:
        process.send_signal(signal.SIGTERM)
        try:
            process.wait(10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
    return process.stdout.read() if process.stdout else ""


@pytest.fixture
def robot(url: str) -> Iterator[subprocess.Popen[str]]:
    process = start(url, "robot.behavior.behavior_command", "door/DoorTraversal.json")
    try:
        yield process
    finally:
        stop(process)


def test_an_edit_through_one_client_is_shown_by_the_other(
    url: str, robot: subprocess.Popen[str], tmp_path: Path
) -> None:
    log_path = tmp_path / "watch.log"
    watcher = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "operator_ui.client.behavior_client_command",
            "--timeout",
            "20",
            "watch",
            "--duration",
            "20",
        ],
        cwd=REPO,
        env={**os.environ, "LCM_DEFAULT_URL": url},
        stdout=log_path.open("w"),
        stderr=subprocess.STDOUT,
        text=True,
    )
    try:
        # the watcher's first view of the tree is what it prints changes against
        deadline = time.monotonic() + 20
        while "execution:" not in log_path.read_text() and time.monotonic() < deadline:
            assert watcher.poll() is None, log_path.read_text()
            time.sleep(0.05)
        edit = client(
            url, "--timeout", "20", "set", "/Approach door/Head up", "pitchInDegrees", "20.0"
        )
        assert edit.returncode == 0, edit.stdout + edit.stderr
        assert "the robot shows it" in edit.stdout
        expected = "/Approach door/Head up: pitchInDegrees 0.0 -> 20.0"
        while expected not in log_path.read_text() and time.monotonic() < deadline:
            time.sleep(0.05)
    finally:
        stop(watcher)
    watched = log_path.read_text()
    assert expected in watched, watched


def test_a_restarted_client_sees_earlier_edits_and_the_robot_stays_up(
    url: str, robot: subprocess.Popen[str]
) -> None:
    assert client(url, "--timeout", "20", "set", "/", "concurrencyEnabled", "false").returncode == 0
    moved = client(
        url, "--timeout", "20", "move", "/Identify door/Look at door", "/Approach door", "0"
    )
    assert moved.returncode == 0, moved.stdout + moved.stderr
    shown = client(url, "--timeout", "20", "show")
    assert shown.returncode == 0
    lines = shown.stdout.splitlines()
    assert lines[2].endswith("Look at door  [NeckAction]"), shown.stdout
    assert any(
        line.startswith("execution:") and "concurrencyEnabled false" in line for line in lines
    )
    assert robot.poll() is None


def test_garbage_on_the_tree_channel_is_counted_and_the_robot_survives(
    url: str, robot: subprocess.Popen[str]
) -> None:
    lc = lcm.LCM(url)
    heartbeats: list[heartbeat_t] = []
    lc.subscribe(channels.HEARTBEAT, lambda _, data: heartbeats.append(heartbeat_t.decode(data)))

    def wait_for(condition: Callable[[heartbeat_t], bool]) -> bool:
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline:
            if any(beat.process_name == "behavior" and condition(beat) for beat in heartbeats):
                return True
            lc.handle_timeout(100)
        return False

    assert wait_for(lambda beat: True), "the robot published no heartbeat"
    forged = heartbeat_t()
    forged.process_name = "not a tree"
    for data in (b"\x00" * 7, b"garbage" * 100, forged.encode()):
        lc.publish(channels.BEHAVIOR_TREE, data)
    assert wait_for(
        lambda beat: beat.last_error.startswith("dropped BEHAVIOR_TREE (decode): decode: not a")
        and beat.messages_rejected >= 3
        and "BEHAVIOR_TREE decode=" in beat.rejections
    )
    assert robot.poll() is None
    assert client(url, "--timeout", "20", "show").returncode == 0


def test_the_client_says_so_when_no_robot_answers(url: str) -> None:
    result = client(url, "--timeout", "1", "show")
    assert result.returncode == 3
    assert "no robot answered on BEHAVIOR_TREE within 1 s" in result.stderr
