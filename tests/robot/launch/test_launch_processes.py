"""bin/launch sim as a real process tree: heartbeats, a SIGKILLed child restarted, clean Ctrl-C;
the launcher restarting a child that is alive but silent."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import threading
from pathlib import Path

import lcm
import pytest

from robot.launch.launcher import Launcher
from robot.launch.process_spec import ProcessSpec
from robot.launch.supervisor import Supervisor
from robot.logs.log_sidecar import LogSidecar

from ..conftest import wait_for

REPO = Path(__file__).resolve().parents[3]
pytestmark = pytest.mark.slow


def descendants(pid: int) -> set[int]:
    """Every live process below ``pid`` (from /proc)."""
    parents: dict[int, int] = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            parents[int(entry.name)] = int(stat.rsplit(")", 1)[1].split()[1])
    found, frontier = set(), {pid}
    while frontier:
        frontier = {child for child, parent in parents.items() if parent in frontier}
        found |= frontier
    return found


def alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def test_launch_sim_restarts_a_killed_process_and_ctrl_c_leaves_nothing(tmp_path: Path) -> None:
    url = f"udpm://239.255.76.67:{7100 + os.getpid() % 200}?ttl=0&recv_buf_size=4194304"
    try:
        lcm.LCM(url)
    except RuntimeError as error:
        pytest.skip(f"no LCM multicast here ({error}); bin/test runs in a network namespace")
    log = tmp_path / "run.lcmlog"
    output = tmp_path / "launch.txt"
    with output.open("wb") as stream:
        launcher = subprocess.Popen(
            [str(REPO / "bin" / "launch"), "sim", "--tree", "look/LookAround.json",
             "--record", str(log)],
            env={**os.environ, "LCM_DEFAULT_URL": url},
            stdout=stream,
            stderr=subprocess.STDOUT,
        )

    def text() -> str:
        return output.read_text(errors="replace")

    pids: set[int] = set()
    try:
        for name in ("controller", "estimator", "sim", "behavior", "record"):
            wait_for(lambda: f"launch: {name}: running" in text(), 180, f"{name} to run")
        estimator = int(re.search(r"launch: estimator: started \(pid (\d+)\)", text())[1])
        os.kill(estimator, signal.SIGKILL)
        wait_for(
            lambda: "launch: estimator: exited (killed by signal 9); restarting" in text(),
            30,
            "the launcher to see the kill",
        )
        wait_for(lambda: "launch: estimator: restarted (pid" in text(), 30, "the restart")
        restarted = int(re.search(r"launch: estimator: restarted \(pid (\d+)", text())[1])
        wait_for(
            lambda: text().count("launch: estimator: running") >= 2, 60, "the new heartbeat"
        )
        pids = descendants(launcher.pid)
        assert restarted in pids and estimator not in pids
        assert len(pids) >= 6, text()  # five processes and the recorder's lcm-logger

        launcher.send_signal(signal.SIGINT)
        launcher.wait(30)
    finally:
        if launcher.poll() is None:
            launcher.kill()
            launcher.wait()
        for pid in pids:  # only if the test failed: the launcher should have stopped them
            if alive(pid):
                os.kill(pid, signal.SIGKILL)

    assert launcher.returncode == 0, text()
    assert [pid for pid in pids if alive(pid)] == [], text()
    assert "launch: everything stopped in" in text()
    sidecar = LogSidecar.read(LogSidecar.path_for(log))
    names = [process.name for process in sidecar.processes]
    assert names.count("estimator") == 2 and {"sim", "controller", "behavior"} <= set(names)
    assert sum(1 for _ in lcm.EventLog(str(log), "r")) > 0


BEATER = """
import sys, time
import lcm
from lcmtypes.heartbeat_publisher import HeartbeatPublisher
publisher = HeartbeatPublisher(lcm.LCM(sys.argv[1]), "beater", 50.0)
while True:
    publisher.iteration(time.monotonic(), int(time.time() * 1e6))
    time.sleep(0.02)
"""


def test_a_process_alive_but_silent_is_killed_and_restarted_and_the_log_says_so() -> None:
    url = f"udpm://239.255.76.67:{7400 + os.getpid() % 200}?ttl=0"
    try:
        lc = lcm.LCM(url)
    except RuntimeError as error:
        pytest.skip(f"no LCM multicast here ({error}); bin/test runs in a network namespace")
    spec = ProcessSpec("beater", (sys.executable, "-c", BEATER, url))
    supervisor = Supervisor([spec], max_restarts=1, stale_after_s=1.0, restart_stale_after_s=3.0)
    lines: list[str] = []
    launcher = Launcher(lc, supervisor, dict(os.environ), print_line=lines.append)
    thread = threading.Thread(target=launcher.run, daemon=True)
    thread.start()

    def said(text: str) -> bool:
        return any(text in line for line in list(lines))

    stopped: int | None = None
    try:
        wait_for(lambda: said("launch: beater: running"), 60, "the first heartbeat")
        stopped = int(re.search(r"beater: started \(pid (\d+)\)", "\n".join(lines))[1])
        os.kill(stopped, signal.SIGSTOP)  # alive, but it publishes nothing
        wait_for(lambda: said("killing it to restart it"), 60, "the launcher to give up on it")
        wait_for(lambda: said("beater: exited (killed by signal 9); restarting"), 30, "the kill")
        wait_for(lambda: said("beater: restarted (pid"), 30, "the restart")
        wait_for(lambda: sum("beater: running" in line for line in lines) >= 2, 60, "new beats")
        assert not alive(stopped)
        restarted = int(re.search(r"beater: restarted \(pid (\d+)", "\n".join(lines))[1])
        assert restarted != stopped and alive(restarted)
    finally:
        launcher.stop()
        thread.join(30)
        if stopped is not None and alive(stopped):  # only if the test failed
            os.kill(stopped, signal.SIGCONT)
            os.kill(stopped, signal.SIGKILL)
    assert not thread.is_alive()
    assert not launcher.children and not alive(restarted)
    assert [line for line in lines if "no heartbeat for" in line][0].startswith(
        "launch: beater: no heartbeat for"
    )
    assert said("launch: everything stopped in")
