"""bin/fuzz-lcm against a running stack on both networks: everything stays up and counts, and
the running behavior completes every node as it would without the fuzz.

The test fuzzes 6 s at 400 Hz. The long runs of issue 11 ("60 s at 1 kHz") are the same test:
``HUMANOID_FUZZ_SECONDS=60 HUMANOID_FUZZ_RATE=1000 bin/test tests/robot/fuzz/test_fuzz_stack.py
-s``, which prints every process's counts beside the hostile messages sent on the channels it
subscribes to (``bin/fuzz-lcm --report``).

The watcher and the operator here keep handling LCM while the fuzz runs: LCM queues at most 30
messages per subscription and drops the newer ones, so an observer that stops reading sees the
heartbeats and tree of the fuzz's first moments long after (this once looked like tiny counts
and a stalled robot clock).
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import lcm
import pytest
from operator_ui.client.behavior_client import BehaviorClient

from behaviors.io import BehaviorFileLoader
from behaviors.link.operator_key import load_key
from lcmtypes import channels, controller_status_t
from lcmtypes.guarded_edge import GuardedEdge
from robot.command_api.command_intake import COMMAND_CHANNELS
from robot.scenario.scenario_runner import LOCKSTEP_WAIT_S

REPO = Path(__file__).resolve().parents[3]
FUZZ_SECONDS = os.environ.get("HUMANOID_FUZZ_SECONDS", "6")
FUZZ_RATE = os.environ.get("HUMANOID_FUZZ_RATE", "400")
TREE = "look/LookAround.json"
pytestmark = pytest.mark.slow
# the robot-network channels each process subscribes to, for printing its counts beside what the
# fuzz sent there (the behavior's are many, on both networks: its counts are printed alone)
SUBSCRIBED = {
    "controller": (channels.ROBOT_STATE, *COMMAND_CHANNELS),
    "estimator": (channels.SIM_SENSORS,),
    "sim": (channels.JOINT_COMMAND, channels.SIM_CONTROL),
    "kinematic-robot": COMMAND_CHANNELS,
}

STACKS = {
    "kinematic": [("kinematic-robot", ["robot.kinematic.kinematic_robot_process"])],
    # in lockstep with the scenarios' waits: the fuzz takes both cores here, and a state or
    # command later than the real robot's 0.5 s timeouts is starvation, not the fuzz's effect
    "dynamic": [
        (
            "controller",
            [
                "robot.control.wholebody.controller_process",
                "--state-timeout",
                f"{LOCKSTEP_WAIT_S:g}",
            ],
        ),
        ("estimator", ["robot.estimation.estimator_process"]),
        (
            "sim",
            [
                "robot.sim.sim_process",
                "--world",
                "flat",
                "--camera-rate",
                "0",
                "--command-timeout",
                f"{LOCKSTEP_WAIT_S:g}",
            ],
        ),  # fmt: skip
    ],
}


@pytest.fixture
def env(two_networks_env: dict[str, str]) -> dict[str, str]:
    return two_networks_env


@pytest.fixture(params=sorted(STACKS))
def stack(
    request: Any, env: dict[str, str], tmp_path: Path
) -> Iterator[dict[str, subprocess.Popen[str]]]:
    processes: dict[str, subprocess.Popen[str]] = {}
    events = ["--events", str(tmp_path / "events.jsonl")]
    # the behavior's log goes to a file: it logs the first drops of every channel and reason,
    # and a pipe nobody reads fills up and blocks it (its robot time then seems to stall)
    log = (tmp_path / "behavior.log").open("w")
    try:
        for name, args in [
            *STACKS[request.param],
            ("behavior", ["robot.behavior.behavior_command", TREE, *events]),
        ]:
            processes[name] = subprocess.Popen(
                [sys.executable, "-m", *args],
                cwd=REPO,
                env=env,
                stdout=log if name == "behavior" else subprocess.DEVNULL,
                stderr=subprocess.STDOUT if name == "behavior" else subprocess.DEVNULL,
                text=True,
            )
        yield processes
    finally:
        log.close()
        for process in processes.values():
            if process.poll() is None:
                process.terminate()
        for process in processes.values():
            try:
                process.wait(10)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()


class Watcher:
    """Heartbeats, controller status and ground truth, through a guarded edge of its own."""

    def __init__(self, url: str) -> None:
        self.edge = GuardedEdge(lcm.LCM(url))
        self.beats: dict[int, Any] = {}
        self.counts: dict[int, list[tuple[float, int]]] = {}  # pid -> (heard at, dropped)
        self.modes: list[int] = []
        self.reasons: list[str] = []
        self.pelvis_z: list[float] = []
        self.edge.subscribe(channels.HEARTBEAT, self._beat)
        self.edge.subscribe(channels.CONTROLLER_STATUS, self._status, in_order=True)
        self.edge.subscribe(
            channels.GROUND_TRUTH,
            lambda _c, m: self.pelvis_z.append(m.pelvis_pose.position.z),
            in_order=True,
        )

    def _beat(self, _channel: str, beat: Any) -> None:
        self.beats[beat.pid] = beat
        self.counts.setdefault(beat.pid, []).append((time.monotonic(), beat.messages_rejected))

    def counted_since(self, since_s: float, pids: Any) -> bool:
        """Every process sent two heartbeats after ``since_s`` (the second one after it handled
        what it had queued then), the last with a non-zero count. Counts go on growing slowly
        without any fuzz (stale lockstep commands, the robot's own replays)."""
        for pid in pids:
            heard = [count for at, count in self.counts.get(pid, []) if at > since_s]
            if len(heard) < 2 or heard[-1] == 0:
                return False
        return True

    def _status(self, _channel: str, status: Any) -> None:
        self.modes.append(status.mode)
        self.reasons.append(status.mode_reason)

    def wait_for(
        self,
        condition: Callable[[], bool],
        timeout_s: float = 60.0,
        operator: BehaviorClient | None = None,
    ) -> bool:
        """Handle LCM (and tick the operator, if any) until ``condition()``; False on timeout."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if condition():
                return True
            if operator is None:
                self.edge.handle_timeout(100)
            else:
                while self.edge.handle_timeout(0) > 0:
                    pass
                operator.loop.step()
        return False


def leaf_events(path: Path) -> list[tuple[str, str]]:
    """(event, node path) of every leaf event the behavior wrote, in order, and its end (not
    the nodes' log messages)."""
    if not path.exists():
        return []
    lines = [json.loads(line) for line in path.read_text().splitlines() if line.strip()]
    return [(line["event"], line["path"]) for line in lines if line["event"] != "log"]


def test_fuzzing_both_networks_kills_nothing_and_every_process_counts(
    env: dict[str, str], stack: dict[str, subprocess.Popen[str]], tmp_path: Path
) -> None:
    watcher = Watcher(env["LCM_DEFAULT_URL"])
    pids = {process.pid: name for name, process in stack.items()}
    assert watcher.wait_for(lambda: set(pids) <= set(watcher.beats)), "a process is silent"
    operator = BehaviorClient(
        lcm.LCM(env["HUMANOID_OPERATOR_LINK_URL"]), key=load_key(Path(env["HUMANOID_OPERATOR_KEY"]))
    )
    assert operator.wait_for_robot(30)
    shown = operator.set_field("/", "automaticExecution", True)
    assert operator.loop.run_until(shown, 20), "the robot did not start the tree"

    robot_time_before_s = operator.robot_snapshot.utime / 1e6  # type: ignore[union-attr]
    report = tmp_path / "fuzz.json"
    fuzz = subprocess.Popen(
        [sys.executable, "-m", "robot.fuzz.fuzz_command", "--seconds", FUZZ_SECONDS]
        + ["--rate", FUZZ_RATE, "--seed", "11", "--url", env["LCM_DEFAULT_URL"]]
        + ["--url", env["HUMANOID_OPERATOR_LINK_URL"], "--report", str(report)],
        cwd=REPO,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        # the observers read on while the fuzz runs, so what they hear after it is fresh
        watcher.wait_for(lambda: fuzz.poll() is not None, float(FUZZ_SECONDS) + 120, operator)
    finally:
        if fuzz.poll() is None:
            fuzz.kill()
    out, err = fuzz.communicate(timeout=30)
    assert fuzz.returncode == 0, err
    print(out)
    fuzz_end_s = time.monotonic()
    watcher.modes.clear()
    watcher.pelvis_z.clear()
    # the counts once every process has handled what it had queued
    assert watcher.wait_for(lambda: watcher.counted_since(fuzz_end_s, pids), 60.0, operator), {
        name: [(round(at - fuzz_end_s, 1), n) for at, n in watcher.counts.get(pid, [])[-4:]]
        for pid, name in pids.items()
    }
    sent = json.loads(report.read_text())
    total = sum(sum(kinds.values()) for url in sent["sent"].values() for kinds in url.values())
    print(f"fuzz-lcm sent {total} messages at {sent['rate_hz']:.0f} Hz")
    for pid, name in pids.items():
        beat = watcher.beats[pid]
        robot_net = sent["sent"][env["LCM_DEFAULT_URL"]]
        aimed = sum(sum(robot_net.get(c, {}).values()) for c in SUBSCRIBED.get(name, ()))
        beside = f" (fuzz sent {aimed} on its channels)" if name in SUBSCRIBED else ""
        print(f"{name}: {beat.messages_rejected} dropped{beside}: {beat.rejections}")
        assert stack[name].poll() is None, f"{name} died"
    assert (
        "link/" in next(b for p, b in watcher.beats.items() if pids.get(p) == "behavior").rejections
    )
    if "sim" in stack:
        # standing, with the controller walking: on a loaded machine the controller may still be
        # in its stale-state hold for a moment after the fuzz (states late), so wait for it
        def walking() -> bool:
            return (
                len(watcher.pelvis_z) > 100
                and len(watcher.modes) > 100
                and statistics.median(watcher.modes[-100:]) == controller_status_t.WALKING
            )

        assert watcher.wait_for(walking, 60.0, operator), sorted(set(watcher.reasons[-300:]))
        print(f"controller walking again {time.monotonic() - fuzz_end_s:.1f} s after the fuzz")
        assert statistics.median(watcher.pelvis_z[-100:]) > 0.6, "the robot fell"
    # the behavior's progress: robot time went on through the fuzz, and the tree completes every
    # leaf once, in the tree's order, as it does unfuzzed (the tree has no branches to take)
    events_file = tmp_path / "events.jsonl"
    assert watcher.wait_for(
        lambda: ("finished", "/") in leaf_events(events_file), 180.0, operator
    ), leaf_events(events_file)[-10:]
    robot_time_after_s = operator.robot_snapshot.utime / 1e6  # type: ignore[union-attr]
    assert robot_time_before_s < robot_time_after_s < robot_time_before_s + 3600
    events = leaf_events(events_file)
    leaves = [leaf.name for leaf in BehaviorFileLoader().load(TREE).root.leaves()]
    succeeded = [path.rsplit("/", 1)[-1] for event, path in events if event == "succeeded"]
    started = [path.rsplit("/", 1)[-1] for event, path in events if event == "started"]
    assert sorted(started) == sorted(leaves) and sorted(succeeded) == sorted(leaves), events
    assert [event for event, _ in events if event not in ("started", "succeeded")] == ["finished"]
    assert _in_tree_order(started, leaves), events


def _in_tree_order(started: list[str], leaves: list[str]) -> bool:
    """The leaves started in the tree's order; two that start together (execute-after) may be
    logged either way round."""
    return all(abs(started.index(leaf) - index) <= 1 for index, leaf in enumerate(leaves))
