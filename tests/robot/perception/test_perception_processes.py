"""bin/perception as its own process beside bin/sim, bin/estimator and bin/pd-stand."""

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

from lcmtypes import channels, detection_list_t

REPO = Path(__file__).resolve().parents[3]
pytestmark = pytest.mark.slow


@pytest.fixture
def url() -> str:
    candidate = f"udpm://239.255.76.67:{7500 + os.getpid() % 200}?ttl=0&recv_buf_size=4194304"
    try:
        lcm.LCM(candidate)
    except RuntimeError as error:
        pytest.skip(f"no LCM multicast here ({error}); bin/test runs in a network namespace")
    return candidate


class Processes:
    def __init__(self, url: str) -> None:
        self.url = url
        self.running: list[subprocess.Popen[str]] = []

    def start(self, module: str, *args: str) -> subprocess.Popen[str]:
        process = subprocess.Popen(
            [sys.executable, "-m", module, *args],
            cwd=REPO,
            env={**os.environ, "LCM_DEFAULT_URL": self.url, "MUJOCO_GL": "egl"},
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            text=True,
        )
        self.running.append(process)
        return process

    def stop_all(self) -> None:
        for process in self.running:
            if process.poll() is None:
                process.send_signal(signal.SIGTERM)
        for process in self.running:
            try:
                process.wait(10)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()


@pytest.fixture
def processes(url: str) -> Iterator[Processes]:
    running = Processes(url)
    try:
        yield running
    finally:
        running.stop_all()


def wait_for(lc: lcm.LCM, condition: Callable[[], bool], timeout_s: float) -> bool:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        lc.handle_timeout(100)
        if condition():
            return True
    return False


def test_killing_perception_leaves_the_rest_running_and_a_restart_detects_again(
    url: str, processes: Processes
) -> None:
    lc = lcm.LCM(url)
    detections: list[detection_list_t] = []
    states: list[bytes] = []
    lc.subscribe(channels.DETECTIONS, lambda _c, d: detections.append(detection_list_t.decode(d)))
    lc.subscribe(channels.ROBOT_STATE, lambda _c, d: states.append(d))
    sim = processes.start("robot.sim.sim_process", "--world", "door", "--realtime")
    estimator = processes.start("robot.estimation.estimator_process")
    stand = processes.start("robot.control.pd_stand.pd_stand_process")
    perception = processes.start("robot.perception.perception_process")

    def sees_the_door() -> bool:
        return any(d.class_name == "door_panel" for m in detections[-3:] for d in m.detections)

    assert wait_for(lc, sees_the_door, 60.0), "no door_panel detections from bin/perception"
    perception.send_signal(signal.SIGKILL)
    perception.wait(10)
    detections.clear()
    states.clear()
    assert wait_for(lc, lambda: len(states) > 100, 20.0)
    assert detections == []
    assert all(p.poll() is None for p in (sim, estimator, stand))
    processes.start("robot.perception.perception_process")
    assert wait_for(lc, sees_the_door, 60.0), "a restarted bin/perception detects nothing"
