"""Runs a scenario on the multi-process stack: children on a private LCM URL, metrics, stop."""

from __future__ import annotations

import os
import random
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any

from lcmtypes import (
    channels,
    controller_mode_t,
    sim_control_t,
    vector3d_t,
)
from lcmtypes.connection import open_lcm
from lcmtypes.guarded_edge import GuardedEdge
from robot.scenario.controller_scenarios import evaluate
from robot.scenario.scenario_definition import PushSpec, ScenarioDefinition
from robot.scenario.scenario_errors import ScenarioError
from robot.scenario.scenario_metrics import ScenarioMetrics

REPO = Path(__file__).resolve().parents[2]
# how long a child may take to import and subscribe before it prints its start line [s]; perception
# (torch) took over 60 s to start at a host load of 25
READY_TIMEOUT_S = 180.0
# lockstep wait of the sim for each joint command; generous, the PD stand is up before it starts
SIM_COMMAND_TIMEOUT_S = 1.0
LOCKSTEP_WAIT_S = 5.0
"""Wall time the lockstep sim waits for a joint command, and the whole-body controller for a
state, before either gives up. In lockstep nothing moves while one process is late, so on a
loaded host (several processes sharing few cores) a late answer is waited for rather than
damped [s]."""
# a run whose ground truth stops advancing this long has failed [s of wall time]
STALL_TIMEOUT_S = 20.0
# after the last tick, time for the estimator's last states to arrive [s]
DRAIN_S = 0.3
STOP_TIMEOUT_S = 5.0
HANDLE_TIMEOUT_MS = 50


def private_lcm_url(rng: random.Random | None = None) -> str:
    """A loopback multicast URL unlikely to be shared with any other run."""
    rng = rng or random.Random(os.getpid() ^ time.time_ns())
    group = f"239.255.{rng.randint(1, 254)}.{rng.randint(1, 254)}"
    return f"udpm://{group}:{rng.randint(20000, 40000)}?ttl=0&recv_buf_size=4194304"


@dataclass
class ChildProcess:
    """One child of the harness and the file its output goes to."""

    name: str
    popen: subprocess.Popen[bytes]
    log: IO[bytes]
    log_path: Path

    def output(self) -> str:
        """Everything the child printed so far."""
        self.log.flush()
        return self.log_path.read_text(errors="replace")

    def running(self) -> bool:
        """Whether it has not exited."""
        return self.popen.poll() is None


@dataclass
class ScenarioResult:
    """The outcome of one run; ``as_json`` gives the object ``bin/scenario --json`` prints.

    ``failures`` are the lines of what failed inside the run (a behavior's failed leaves, each
    with its last log message); ``error`` is why the run itself could not go on.
    """

    scenario: str
    params: dict[str, float | str]
    success: bool
    fell: bool
    metrics: dict[str, float]
    robot_time_s: float
    wall_time_s: float
    error: str = ""
    child_pids: list[int] = field(default_factory=list)
    failures: list[str] = field(default_factory=list)

    def as_json(self) -> dict[str, Any]:
        """The JSON object: NaN metrics become null."""

        def clean(value: float) -> float | None:
            return None if value != value else value

        result: dict[str, Any] = {
            "scenario": self.scenario,
            "params": self.params,
            "success": self.success,
            "fell": self.fell,
            "metrics": {key: clean(value) for key, value in self.metrics.items()},
            "robot_time_s": self.robot_time_s,
            "wall_time_s": self.wall_time_s,
        }
        if self.failures:
            result["failures"] = self.failures
        if self.error:
            result["error"] = self.error
        return result


class ScenarioRunner:
    """Starts the processes of a scenario, watches GROUND_TRUTH and ROBOT_STATE, stops them.

    The PD stand or the controller (``stack``) and the estimator start first; the lockstep sim
    starts once both have said they listen, so no tick goes unanswered. At ``command_time_s``
    the scenario's commands go out, built from the latest ROBOT_STATE. The run ends when ground
    truth reaches ``duration_s`` of robot time; every child is then stopped by pid (SIGTERM,
    SIGKILL after a timeout), also when anything fails.

    Args:
        definition: the scenario.
        params: its checked parameters (``ScenarioDefinition.parameters``).
        seed: the sim's seed.
        url: the LCM URL of the run; a private one when None.
        python: the interpreter of the children.
    """

    def __init__(
        self,
        definition: ScenarioDefinition,
        params: Mapping[str, float],
        *,
        seed: int = 0,
        url: str | None = None,
        python: str = sys.executable,
    ) -> None:
        self.definition = definition
        self.params = dict(params)
        self.seed = seed
        self.url = url or private_lcm_url()
        self.python = python
        self.children: list[ChildProcess] = []
        self.metrics = ScenarioMetrics()
        self.push_sent_at_s: float | None = None
        self.commands_sent_at_s: float | None = None
        self.targets: dict[str, Any] = {}
        self.last_truth: Any = None
        self.last_estimate: Any = None
        self.damping_reason = ""
        self.sim_started_s: float | None = None
        self._logs = tempfile.TemporaryDirectory(prefix="scenario-")

    def _start(self, name: str, module: str, *args: str) -> ChildProcess:
        log_path = Path(self._logs.name) / f"{name}.log"
        log = log_path.open("wb")
        env = {**os.environ, "LCM_DEFAULT_URL": self.url, "PYTHONUNBUFFERED": "1"}
        env.setdefault("MUJOCO_GL", "egl")
        popen = subprocess.Popen(
            [self.python, "-m", module, *args],
            cwd=REPO,
            env=env,
            stdin=subprocess.DEVNULL,
            stdout=log,
            stderr=subprocess.STDOUT,
        )
        child = ChildProcess(name, popen, log, log_path)
        self.children.append(child)
        return child

    def _wait_ready(self, child: ChildProcess, banner: str) -> None:
        deadline_s = time.monotonic() + READY_TIMEOUT_S
        while banner not in child.output():
            if not child.running():
                raise ScenarioError(f"{child.name} exited early:\n{child.output()[-2000:]}")
            if time.monotonic() > deadline_s:
                raise ScenarioError(f"{child.name} not ready after {READY_TIMEOUT_S:g} s")
            time.sleep(0.05)

    def stop_children(self) -> None:
        """Stops every child by pid: SIGTERM, then SIGKILL after a timeout."""
        for child in self.children:
            if child.running():
                child.popen.send_signal(signal.SIGTERM)
        for child in self.children:
            try:
                child.popen.wait(STOP_TIMEOUT_S)
            except subprocess.TimeoutExpired:
                child.popen.kill()
                child.popen.wait()
            child.log.close()

    def _send_push(self, lc: Any, push: PushSpec) -> None:
        control = sim_control_t()
        control.utime = self.metrics.last_truth_utime or 0
        control.command = sim_control_t.PUSH
        control.world_name = ""
        control.random_seed = 0
        control.body_name = push.body_name
        force = vector3d_t()
        force.x, force.y, force.z = push.force_in_world_n
        control.force = force
        control.point = vector3d_t()
        control.duration_s = push.duration_s
        lc.publish(channels.SIM_CONTROL, control.encode())
        self.push_sent_at_s = self.metrics.robot_time_s

    def _send_commands(self, lc: Any) -> None:
        build = self.definition.commands
        if build is None or self.commands_sent_at_s is not None or self.last_estimate is None:
            return
        if self.metrics.robot_time_s < self.params.get("command_time_s", 0.0):
            return
        commands = build(self.params, self.last_estimate)
        for channel, message in commands.messages:
            message.utime = int(self.last_estimate.utime)
            lc.publish(channel, message.encode())
        self.targets = dict(commands.targets)
        self.commands_sent_at_s = self.metrics.robot_time_s

    def run(self) -> ScenarioResult:
        """Runs the scenario to its end (or failure) and stops every child."""
        start_s = time.monotonic()
        error = self._run_then_stop()
        metrics = self.metrics.summary()
        if self.push_sent_at_s is not None:
            metrics["push_sent_at_s"] = self.push_sent_at_s
        if self.sim_started_s is not None:
            wall_s = time.monotonic() - self.sim_started_s
            metrics["real_time_factor"] = self.metrics.robot_time_s / wall_s if wall_s else 0.0
        if self.definition.stack == "controller":
            metrics["controller_damping"] = float(bool(self.damping_reason))
            if self.targets and self.last_truth is not None:
                metrics.update(evaluate(self.targets, self.last_truth))
            if self.damping_reason and not error:
                error = f"the controller entered damping: {self.damping_reason}"
        success, fell = self.definition.judge(self.params, metrics)
        result = ScenarioResult(
            scenario=self.definition.name,
            params=dict(self.params),
            success=success and not error,
            fell=fell,
            metrics=metrics,
            robot_time_s=self.metrics.robot_time_s,
            wall_time_s=time.monotonic() - start_s,
            error=error,
            child_pids=[child.popen.pid for child in self.children],
        )
        self._logs.cleanup()
        return result

    def _run_then_stop(self) -> str:
        """Runs ``_run`` and stops every child; returns why the run could not go on, or ""."""
        try:
            self._run()
        except ScenarioError as failure:
            return str(failure)
        finally:
            self.stop_children()
        return ""

    def _check_progress(self, progress: tuple[float, int | None]) -> tuple[float, int | None]:
        """Raises when ground truth stalled or a child died; returns the progress mark."""
        progress_s, progress_utime = progress
        if self.metrics.last_truth_utime != progress_utime:
            progress_s, progress_utime = time.monotonic(), self.metrics.last_truth_utime
        elif time.monotonic() - progress_s > STALL_TIMEOUT_S:
            raise ScenarioError(
                f"no ground-truth progress for {STALL_TIMEOUT_S:g} s at robot time "
                f"{self.metrics.robot_time_s:.3f} s{self._dead_children()}"
            )
        if any(not child.running() for child in self.children):
            raise ScenarioError(f"a child exited during the run{self._dead_children()}")
        return progress_s, progress_utime

    def _start_sim(
        self,
        world: str,
        world_params: Mapping[str, Any],
        camera_rate_hz: float = 0.0,
        command_timeout_s: float = SIM_COMMAND_TIMEOUT_S,
    ) -> None:
        """Starts the lockstep sim on a world (camera at ``camera_rate_hz``) and notes when."""
        params = [
            arg for key, value in world_params.items() for arg in ("--param", f"{key}={value}")
        ]
        self._start(
            "sim",
            "robot.sim.sim_process",
            "--world",
            world,
            "--seed",
            str(self.seed),
            *params,
            "--camera-rate",
            f"{camera_rate_hz:g}",
            "--command-timeout",
            f"{command_timeout_s:g}",
        )
        self.sim_started_s = time.monotonic()

    def _run(self) -> None:
        lc = GuardedEdge(open_lcm(self.url))
        metrics = self.metrics
        duration_utime = int(round(self.params["duration_s"] * 1e6))

        # ticks past the duration (the sim runs on while the run drains) do not count
        def on_truth(_: str, truth: Any) -> None:
            if truth.utime <= duration_utime:
                metrics.add_truth(truth)
                self.last_truth = truth

        def on_estimate(_: str, estimate: Any) -> None:
            if estimate.utime <= duration_utime:
                metrics.add_estimate(estimate)
                self.last_estimate = estimate

        def on_status(_: str, status: Any) -> None:
            if status.mode == controller_mode_t.DAMPING and not self.damping_reason:
                self.damping_reason = status.mode_reason

        lc.subscribe(channels.GROUND_TRUTH, on_truth)
        lc.subscribe(channels.ROBOT_STATE, on_estimate)
        lc.subscribe(channels.CONTROLLER_STATUS, on_status)
        if self.definition.stack == "controller":
            solver = "osqp" if self.params.get("osqp", 0.0) else "quadprog"
            control = self._start(
                "controller",
                "robot.control.wholebody.controller_process",
                "--solver",
                solver,
                "--state-timeout",
                f"{LOCKSTEP_WAIT_S:g}",
            )
            command_timeout_s = LOCKSTEP_WAIT_S
        else:
            control = self._start("pd-stand", "robot.control.pd_stand.pd_stand_process")
            command_timeout_s = SIM_COMMAND_TIMEOUT_S
        estimator = self._start("estimator", "robot.estimation.estimator_process")
        self._wait_ready(control, f"-> {channels.JOINT_COMMAND}")
        self._wait_ready(estimator, f"-> {channels.ROBOT_STATE}")
        self._start_sim("flat", {}, command_timeout_s=command_timeout_s)
        push = self.definition.push(self.params)
        progress = (time.monotonic(), metrics.last_truth_utime)
        while metrics.last_truth_utime is None or metrics.last_truth_utime < duration_utime:
            lc.handle_timeout(HANDLE_TIMEOUT_MS)
            if push is not None and self.push_sent_at_s is None:
                if metrics.robot_time_s >= push.time_s:
                    self._send_push(lc, push)
            self._send_commands(lc)
            progress = self._check_progress(progress)
        drain_end_s = time.monotonic() + DRAIN_S
        while time.monotonic() < drain_end_s:
            lc.handle_timeout(HANDLE_TIMEOUT_MS)

    def _dead_children(self) -> str:
        return "".join(
            f"\n{child.name} exited with {child.popen.returncode}:\n{child.output()[-2000:]}"
            for child in self.children
            if not child.running()
        )
