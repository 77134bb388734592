"""bin/operator as its own process beside bin/behavior and the kinematic robot over multicast."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import lcm
import pytest

REPO = Path(__file__).resolve().parents[3]
pytestmark = pytest.mark.slow
HEAD_UP = "/Approach door/Head up"


@pytest.fixture
def url() -> str:
    candidate = f"udpm://239.255.76.67:{7900 + os.getpid() % 90}?ttl=0&recv_buf_size=4194304"
    try:
        lcm.LCM(candidate)
    except RuntimeError as error:
        pytest.skip(f"no LCM multicast here ({error}); bin/test runs in a private netns")
    return candidate


def start(url: str, display: str, module: str, *args: str) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-m", module, *args],
        cwd=REPO,
        env={**os.environ, "LCM_DEFAULT_URL": url, "DISPLAY": display},
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )


def stop(process: subprocess.Popen[str]) -> None:
    if process.poll() is None:
        process.send_signal(signal.SIGTERM)
        try:
            process.wait(10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


@pytest.fixture
def robot(url: str, display: str) -> Iterator[None]:
    processes = [
        start(url, display, "robot.kinematic.kinematic_robot_process"),
        start(url, display, "robot.behavior.behavior_command", "door/DoorTraversal.json"),
    ]
    try:
        yield
    finally:
        for process in processes:
            stop(process)


def client(url: str, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [
            sys.executable,
            "-m",
            "operator_ui.client.behavior_client_command",
            "--timeout",
            "30",
            *args,
        ],
        cwd=REPO,
        env={**os.environ, "LCM_DEFAULT_URL": url},
        capture_output=True,
        text=True,
        timeout=90,
    )


def snapshot(url: str, display: str, folder: Path, after_s: float) -> dict[str, object]:
    app = start(
        url,
        display,
        "operator_ui.app.operator_command",
        "--layout",
        str(folder / "layout.ini"),
        "--snapshot",
        str(folder),
        "--after",
        str(after_s),
        "--select",
        HEAD_UP,
    )
    output, _ = app.communicate(timeout=120)
    assert app.returncode == 0, output
    return json.loads((folder / "state.json").read_text())


def test_the_app_shows_the_robots_tree_and_a_client_edit(
    url: str, display: str, robot: None, tmp_path: Path
) -> None:
    edit = client(url, "set", HEAD_UP, "pitchInDegrees", "17.5")
    assert edit.returncode == 0, edit.stdout + edit.stderr
    state = snapshot(url, display, tmp_path, after_s=5)
    assert state["connection"]["state"] == "connected"  # type: ignore[index]
    rows = {row["path"]: row for row in state["BehaviorTreePanel"]["rows"]}  # type: ignore[index]
    assert rows["/"]["type"] == "DoorTraversalDefinition"
    assert rows[HEAD_UP]["status"] in ("next", "executing", "succeeded")
    fields = state["InspectorPanel"]["fields"]  # type: ignore[index]
    assert fields["pitchInDegrees"]["value"] == 17.5
    shown = client(url, "show", HEAD_UP)
    assert "pitchInDegrees = 17.5" in shown.stdout, shown.stdout


def test_killing_the_app_leaves_the_robot_running_and_a_new_app_sees_it(
    url: str, display: str, robot: None, tmp_path: Path
) -> None:
    assert client(url, "set", "/", "automaticExecution", "true").returncode == 0
    app = start(
        url, display, "operator_ui.app.operator_command", "--layout", str(tmp_path / "layout.ini")
    )
    time.sleep(3)
    app.send_signal(signal.SIGKILL)
    app.wait()
    state = snapshot(url, display, tmp_path / "again", after_s=3)
    assert state["connection"]["state"] == "connected"  # type: ignore[index]
    assert state["ExecutionToolbar"]["automaticExecution"] is True  # type: ignore[index]
    shown = client(url, "show")
    assert shown.returncode == 0 and "automaticExecution true" in shown.stdout
