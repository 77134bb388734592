"""Deleting running walk and arm nodes with bin/behavior-client, or stopping execution with
``bin/behavior-client stop``, stops them on both robots.

The whole stack runs as separate processes over loopback multicast: the kinematic robot, or
the lockstep sim, estimator and whole-body controller, with bin/behavior running a tree whose
walk and arm move at once. The client talks to it signed, over the operator link. Once both
move, the client deletes both nodes, or stops execution; the walk must end after at most the
step in progress and the arm hold where it is (on the dynamic robot by the simulator's ground
truth), and the robot's log and the tree's root log must say why. A stop also pauses:
automatic execution off, the walk next.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import lcm
import pytest

from behaviors.io.behavior_file_saver import definition_to_json
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.registry.node_registry import by_json_type
from lcmtypes import (
    channels,
    controller_status_t,
    footstep_status_t,
    ground_truth_t,
    robot_state_estimate_t,
)
from robot.model import load_robot_description
from tests.lcm_multicast import multicast_url

REPO = Path(__file__).resolve().parents[3]
pytestmark = pytest.mark.slow

WALK_NAME, ARM_NAME = "Walk far", "Tuck slowly"
GOAL_X_M = 3.0
ARM_DURATION_S = 20.0
"""Long enough that the arm is still far from its target when the second delete lands, seconds
after the first on a loaded host (each client call starts a process and joins the tree) [s]."""
WATCHED_JOINT = "left_elbow"
WAIT_S = 120.0
"""The longest a condition is waited for, wall time; the dynamic stack runs near real time."""


def node(kind: str, name: str, *children: NodeDefinition, **fields: object) -> NodeDefinition:
    definition = by_json_type(kind + "Definition").definition_class(name=name, **fields)
    definition.children.extend(children)
    return definition


def tree_file(directory: Path) -> Path:
    root = node(
        "ActionSequence",
        "StopOnDelete.json",
        node("WalkAction", WALK_NAME, goal_pose={"x": GOAL_X_M}),
        node(
            "ArmAction",
            ARM_NAME,
            side="LEFT",
            preset="TUCKED",
            trajectory_duration=ARM_DURATION_S,
            execute_after_action="Beginning",
        ),
    )
    path = directory / "StopOnDelete.json"
    path.write_text(json.dumps(definition_to_json(root), indent=2))
    return path


class Stack:
    """Child processes on one LCM URL, and what the test hears on it."""

    def __init__(self, url: str, logs: Path) -> None:
        self.url = url
        self.logs = logs
        self.children: dict[str, tuple[subprocess.Popen[bytes], Path]] = {}
        self.lc = lcm.LCM(url)
        self.status: Any = None
        self.joints: dict[str, float] = {}
        self.truth: Any = None
        self.completed: list[int] = []
        self.lc.subscribe(channels.CONTROLLER_STATUS, self._on_status)
        self.lc.subscribe(channels.ROBOT_STATE, self._on_state)
        self.lc.subscribe(channels.GROUND_TRUTH, self._on_truth)
        self.lc.subscribe(channels.FOOTSTEP_STATUS, self._on_footstep)
        # heard all the time, not only inside wait_for: what the test reads right after a client
        # call is what the robot had said by then, not a backlog handled later
        self._listening = True
        self._listener = threading.Thread(target=self._listen, daemon=True)
        self._listener.start()

    def _listen(self) -> None:
        while self._listening:
            self.lc.handle_timeout(50)

    def _on_status(self, _: str, data: bytes) -> None:
        self.status = controller_status_t.decode(data)

    def _on_state(self, _: str, data: bytes) -> None:
        state = robot_state_estimate_t.decode(data)
        self.joints = dict(zip(state.joint_names, state.position))

    def _on_truth(self, _: str, data: bytes) -> None:
        self.truth = ground_truth_t.decode(data)

    def _on_footstep(self, _: str, data: bytes) -> None:
        event = footstep_status_t.decode(data)
        if event.status == footstep_status_t.COMPLETED:
            self.completed.append(event.footstep_index)

    def start(self, name: str, module: str, *args: str) -> None:
        log_path = self.logs / f"{name}.log"
        env = {**os.environ, "LCM_DEFAULT_URL": self.url, "PYTHONUNBUFFERED": "1"}
        env.setdefault("MUJOCO_GL", "egl")
        popen = subprocess.Popen(
            [sys.executable, "-m", module, *args],
            cwd=REPO,
            env=env,
            stdin=subprocess.DEVNULL,
            stdout=log_path.open("wb"),
            stderr=subprocess.STDOUT,
        )
        self.children[name] = (popen, log_path)

    def output(self, name: str) -> str:
        return self.children[name][1].read_text(errors="replace")

    def wait_for(self, what: str, condition: Callable[[], bool], log: str = "") -> None:
        deadline = time.monotonic() + WAIT_S
        while not condition():
            for name, (popen, _) in self.children.items():
                if popen.poll() is not None:
                    raise AssertionError(f"{name} exited waiting for {what}:\n{self.output(name)}")
            if time.monotonic() > deadline:
                detail = self.output(log)[-3000:] if log else ""
                raise AssertionError(f"not seen within {WAIT_S:g} s: {what}\n{detail}")
            time.sleep(0.05)

    def robot_time_s(self) -> float:
        return 0.0 if self.status is None else self.status.utime * 1e-6

    def client(self, *args: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run(
            [sys.executable, "-m", "operator_ui.client.behavior_client_command", *args],
            cwd=REPO,
            env={**os.environ, "LCM_DEFAULT_URL": self.url},
            capture_output=True,
            text=True,
            timeout=WAIT_S,
        )

    def stop(self) -> None:
        self._listening = False
        self._listener.join()
        for popen, _ in self.children.values():
            if popen.poll() is None:
                popen.send_signal(signal.SIGTERM)
        for popen, _ in self.children.values():
            try:
                popen.wait(10)
            except subprocess.TimeoutExpired:
                popen.kill()
                popen.wait()


@pytest.fixture
def url() -> str:
    return multicast_url(7500 + os.getpid() % 200)


@pytest.fixture
def stack(url: str, tmp_path: Path) -> Iterator[Stack]:
    running = Stack(url, tmp_path)
    try:
        yield running
    finally:
        running.stop()


def _start_robot(stack: Stack, robot: str) -> None:
    if robot == "kinematic":
        stack.start("robot", "robot.kinematic.kinematic_robot_process")
        stack.wait_for("the kinematic robot", lambda: stack.status is not None, "robot")
        return
    stack.start("controller", "robot.control.wholebody.controller_process")
    stack.start("estimator", "robot.estimation.estimator_process")
    for name, banner in (
        ("controller", f"-> {channels.JOINT_COMMAND}"),
        ("estimator", f"-> {channels.ROBOT_STATE}"),
    ):
        stack.wait_for(f"{name} ready", lambda name=name, b=banner: b in stack.output(name), name)
    stack.start(
        "sim",
        "robot.sim.sim_process",
        "--world",
        "flat",
        "--camera-rate",
        "0",
        "--command-timeout",
        "1.0",
    )
    stack.wait_for("ground truth", lambda: stack.truth is not None, "sim")


@pytest.mark.parametrize("interrupt", ["delete", "stop"])
@pytest.mark.parametrize("robot", ["kinematic", "dynamic"])
def test_deleting_or_stopping_a_running_walk_and_arm_stops_both_motions(
    stack: Stack, tmp_path: Path, robot: str, interrupt: str
) -> None:
    _start_robot(stack, robot)
    stack.start("behavior", "robot.behavior.behavior_command", str(tree_file(tmp_path)))
    start = load_robot_description().standing_posture[
        load_robot_description().joint_index(WATCHED_JOINT)
    ]
    started = stack.client("--timeout", "60", "set", "/", "automaticExecution", "true")
    assert started.returncode == 0, started.stdout + started.stderr
    stack.wait_for(
        "two steps done and the arm on its way",
        lambda: (
            len(stack.completed) >= 2 and abs(stack.joints.get(WATCHED_JOINT, start) - start) > 0.1
        ),
        "behavior",
    )
    stack.start(
        "watch",
        "operator_ui.client.behavior_client_command",
        "--timeout",
        "60",
        "watch",
        "--duration",
        "60",
    )
    # its first view of the tree is the baseline it prints changes against
    stack.wait_for("the watcher's tree", lambda: "execution:" in stack.output("watch"), "watch")
    reason = "deleted from the tree" if interrupt == "delete" else "by the operator"
    try:
        if interrupt == "delete":
            for name in (WALK_NAME, ARM_NAME):
                deleted = stack.client("--timeout", "60", "delete", f"/{name}")
                assert deleted.returncode == 0, deleted.stdout + deleted.stderr
        else:
            stopped = stack.client("--timeout", "60", "stop")
            assert stopped.returncode == 0, stopped.stdout + stopped.stderr
            assert "stopped execution: the robot shows it" in stopped.stdout
            assert f"stopped '{WALK_NAME}', '{ARM_NAME}'; next is '{WALK_NAME}'" in stopped.stdout
        done_at_delete = len(stack.completed)
        stack.wait_for(
            "walking to end",
            lambda: (
                stack.status.walking_state == controller_status_t.STANDING
                and stack.status.footsteps_remaining == 0
            ),
            "behavior",
        )
        stopped_s = stack.robot_time_s()
        elbow_then = stack.joints[WATCHED_JOINT]
        truth_then = stack.truth
        stack.wait_for("a second of robot time", lambda: stack.robot_time_s() > stopped_s + 1.0)
        # the step in progress lands, and at most one more that had started meanwhile
        assert len(stack.completed) <= done_at_delete + 2
        planned = int(GOAL_X_M / 0.35) + 1
        assert len(stack.completed) < planned
        assert stack.status.walking_state == controller_status_t.STANDING
        # the arm holds where it was stopped, far from its target
        target = load_robot_description().arm_preset("TUCKED", "LEFT")[3]
        assert abs(stack.joints[WATCHED_JOINT] - elbow_then) < 0.05
        assert abs(stack.joints[WATCHED_JOINT] - target) > 0.2
        if robot == "dynamic":
            truth = stack.truth
            moved_m = abs(truth.pelvis_pose.position.x - truth_then.pelvis_pose.position.x)
            assert moved_m < 0.05, f"the pelvis moved {moved_m:.3f} m after walking ended"
            assert truth.pelvis_pose.position.x < GOAL_X_M - 1.0
            elbow = dict(zip(truth.joint_names, truth.position))[WATCHED_JOINT]
            assert abs(elbow - target) > 0.2
            assert truth.pelvis_pose.position.z > 0.7  # still standing
        stack.wait_for(
            "the root's log in the watcher",
            lambda: all(f"stopped '{n}'" in stack.output("watch") for n in (WALK_NAME, ARM_NAME)),
            "watch",
        )
        if interrupt == "stop":  # paused on the walk; the nodes are still there
            shown = stack.client("--timeout", "60", "show")
            assert shown.returncode == 0, shown.stdout + shown.stderr
            assert "execution: automaticExecution false," in shown.stdout, shown.stdout
            assert "[executing]" not in shown.stdout, shown.stdout
            walk_lines = [line for line in shown.stdout.splitlines() if WALK_NAME in line]
            assert walk_lines and "[next]" in walk_lines[0], shown.stdout
    finally:
        watched = stack.output("watch")
    robot_log = stack.output("behavior")
    for name in (WALK_NAME, ARM_NAME):
        assert f"stopped '{name}': {reason}" in robot_log, robot_log[-3000:]
        assert f"stopped '{name}': {reason}" in watched, watched[-3000:]
