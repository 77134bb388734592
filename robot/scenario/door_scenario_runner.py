"""Runs the door scenario: sim, estimator, controller and behavior as processes, judged by truth."""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from lcmtypes import (
    channels,
    controller_mode_t,
    controller_status_t,
    ground_truth_t,
    sim_sensors_t,
)
from lcmtypes.connection import open_lcm
from robot.scenario.door_scenario import (
    BRANCHES,
    CAMERA_RATE_HZ,
    DOOR_TREE,
    PERCEPTION_MODELS,
    door_world_parameters,
    draw_door,
)
from robot.scenario.door_traversal_judge import DoorTraversalJudge
from robot.scenario.scenario_definition import ScenarioDefinition
from robot.scenario.scenario_errors import ScenarioError
from robot.scenario.scenario_runner import (
    HANDLE_TIMEOUT_MS,
    LOCKSTEP_WAIT_S,
    ScenarioResult,
    ScenarioRunner,
)

STOPPED_GRACE_S = 2.0
"""Robot time the run goes on after the behavior stopped or finished, to see the robot settle."""
MISS_OFFSET_M = 0.10
"""How far below the lever ``miss_first_grasp`` puts the first door panel estimate [m]."""
EVENTS_PERIOD_S = 0.5
"""Wall time between looks at the behavior's event file [s]."""
WRIST_BASELINE_SAMPLES = 200
"""Sensor ticks at the start whose mean wrist force counts as the hand's own weight."""


def _norm(vector: Any) -> float:
    return float(math.sqrt(vector.x**2 + vector.y**2 + vector.z**2))


class DoorScenarioRunner(ScenarioRunner):
    """The door scenario on separate processes over loopback multicast, in lockstep.

    The controller, the estimator, the behavior host (``bin/behavior`` with automatic
    execution from ``settle_s``) and perception (``bin/perception`` with the detector's model;
    the sim renders the head camera) start first, then the lockstep sim on the door world drawn
    from the seed. With ``detector=ground_truth_scene`` no perception runs: the development
    harness ``robot.scenario.ground_truth_behavior_process`` hosts the tree instead. Success is
    ``DoorTraversalJudge``'s: the pelvis through the doorway, 0.5 m past the door plane and
    standing, within ``duration_s``, nothing fell and the controller never damped. The
    behavior's leaf events say which branch it acted on, which leaves failed (with their last
    message) and how many retries it made (gotos of the door branch that ran).

    Args:
        definition: ``DOOR_SCENARIO``.
        params: its checked numeric parameters.
        strings: hinge, opening, detector.
        seed: the seed of the door's draws.
        on_event: called with each event of the behavior (a leaf started, succeeded or failed,
            a node's log message, the end) as the run goes, within half a second of wall time.
        on_end: called once the run is judged, before its processes are stopped (e.g. an
            operator app's last snapshot, taken while the robot is still there).
    """

    def __init__(
        self,
        definition: ScenarioDefinition,
        params: Mapping[str, float],
        strings: Mapping[str, str],
        *,
        seed: int = 0,
        on_event: Callable[[dict[str, Any]], None] | None = None,
        on_end: Callable[[], None] = lambda: None,
    ) -> None:
        super().__init__(definition, params, seed=seed)
        self.on_event = on_event
        self.on_end = on_end
        self.events: list[dict[str, Any]] = []
        self._events_read = 0
        self.strings = dict(strings)
        self.drawn = draw_door(seed, params)
        self.world = door_world_parameters(self.drawn, strings, params["start_open_deg"])
        self.judge = DoorTraversalJudge(self.drawn["width_m"], params["min_pelvis_height_m"])
        self.events_path = Path(self._logs.name) / "events.jsonl"
        self.wrist_baseline_n: dict[str, list[float]] = {"left": [], "right": []}
        self.max_hand_force_n = 0.0
        self.controller_mode_reason = ""

    def _behavior_command(self) -> tuple[str, list[str]]:
        args = [DOOR_TREE, "--events", str(self.events_path)]
        args += ["--automatic-after", f"{self.params['settle_s']:g}"]
        detector = self.strings["detector"]
        if detector == "ground_truth_scene":
            door = {
                key: self.world[key] for key in ("hinge", "opening", "width_m", "lever_height_m")
            }
            if self.params["miss_first_grasp"]:
                door["miss_first_grasp_m"] = MISS_OFFSET_M
            for key, value in door.items():
                args += ["--door", f"{key}={value}"]
            return "robot.scenario.ground_truth_behavior_process", args
        if self.params["miss_first_grasp"]:
            raise ScenarioError(
                "miss_first_grasp needs detector=ground_truth_scene for now: the miss is put "
                "into the ground-truth scene, not into perception"
            )
        return "robot.behavior.behavior_command", args

    def _on_sensors(self, data: bytes) -> None:
        sensors = sim_sensors_t.decode(data)
        for side in ("left", "right"):
            force_n = _norm(getattr(sensors, f"{side}_wrist_wrench").force)
            baseline = self.wrist_baseline_n[side]
            if len(baseline) < WRIST_BASELINE_SAMPLES:
                baseline.append(force_n)
                continue
            self.max_hand_force_n = max(self.max_hand_force_n, force_n - float(np.mean(baseline)))

    def _read_events(self) -> list[dict[str, Any]]:
        """The events written since the last read (whole lines only), also kept in ``events``."""
        if not self.events_path.exists():
            return []
        with self.events_path.open("rb") as handle:
            handle.seek(self._events_read)
            chunk = handle.read()
        complete = chunk[: chunk.rfind(b"\n") + 1]
        self._events_read += len(complete)
        new = [json.loads(line) for line in complete.splitlines() if line.strip()]
        self.events += new
        if self.on_event is not None:
            for event in new:
                self.on_event(event)
        return new

    def run(self) -> ScenarioResult:
        """Runs the traversal to success, a stop, a fall or ``duration_s``, then stops all."""
        start_s = time.monotonic()
        error = self._run_then_stop()
        self._read_events()
        self._logs.cleanup()
        return self._result(self.events, error, time.monotonic() - start_s)

    def _result(self, events: list[dict[str, Any]], error: str, wall_s: float) -> ScenarioResult:
        judge = self.judge
        started = [e for e in events if e["event"] == "started"]
        branch = next(
            (
                kind
                for e in started
                for name, kind in BRANCHES.items()
                if f"/{name}/" in e["path"] or e["path"].endswith(f"/{name}")
            ),
            "NONE",
        )
        failures = [e for e in events if e["event"] == "failed"]
        # a retry is the door branch going back to try again: one of its gotos ran
        caught = [
            e
            for e in started
            if e.get("type") == "GotoNodeDefinition"
            and any(f"/{name}/" in e["path"] for name in BRANCHES)
        ]
        expected = f"{self.world['hinge']}_{self.world['opening']}"
        rtf = 0.0
        if self.sim_started_s is not None:
            sim_wall_s = time.monotonic() - self.sim_started_s
            rtf = judge.robot_time_s / sim_wall_s if sim_wall_s > 0 else 0.0
        metrics = {
            "robot_time_s": judge.robot_time_s,
            "door_type_correct": float(branch == expected),
            "retries": float(len(caught)),
            "leaf_failures": float(len(failures)),
            "max_hand_force_n": self.max_hand_force_n,
            "fell": float(judge.fell),
            "real_time_factor": rtf,
            "pelvis_height_min_m": judge.pelvis_height_min_m,
            "pelvis_past_door_plane_m": judge.beyond_m,
            "controller_damping": float(bool(self.damping_reason)),
        }
        if self.damping_reason and not error:
            error = f"the controller entered damping: {self.damping_reason}"
        if not judge.succeeded and not error:
            stopped = next((e for e in events if e["event"] in ("stopped", "finished")), None)
            if stopped is not None:
                error = f"the behavior {stopped['event']} at {stopped['time_s']:.1f} s robot time"
            else:
                error = f"not through the door after {judge.robot_time_s:.1f} s of robot time"
        params: dict[str, float | str] = {
            **self.strings,
            "seed": float(self.seed),
            **{k: v for k, v in self.params.items() if not math.isnan(v)},
            **self.drawn,
            "branch": branch,
        }
        return ScenarioResult(
            scenario=self.definition.name,
            params=params,
            success=judge.succeeded and not error,
            fell=judge.fell,
            metrics=metrics,
            robot_time_s=judge.robot_time_s,
            wall_time_s=wall_s,
            error=error,
            child_pids=[child.popen.pid for child in self.children],
            failures=[
                f"{e['path']} at {e['time_s']:.1f} s: {e.get('message', '')}".rstrip(": ")
                for e in failures
            ],
        )

    def _run(self) -> None:
        lc = open_lcm(self.url)
        judge = self.judge
        duration_s = self.params["duration_s"]

        def on_truth(_: str, data: bytes) -> None:
            truth = ground_truth_t.decode(data)
            if truth.utime * 1e-6 <= duration_s:
                judge.add(truth)
                self.metrics.last_truth_utime = truth.utime

        def on_status(_: str, data: bytes) -> None:
            status = controller_status_t.decode(data)
            if status.mode == controller_mode_t.DAMPING and not self.damping_reason:
                self.damping_reason = status.mode_reason

        lc.subscribe(channels.GROUND_TRUTH, on_truth)
        lc.subscribe(channels.CONTROLLER_STATUS, on_status)
        lc.subscribe(channels.SIM_SENSORS, lambda _, data: self._on_sensors(data))
        control = self._start(
            "controller",
            "robot.control.wholebody.controller_process",
            "--solver",
            "quadprog",
            "--state-timeout",
            f"{LOCKSTEP_WAIT_S:g}",
        )
        estimator = self._start("estimator", "robot.estimation.estimator_process")
        module, args = self._behavior_command()
        behavior = self._start("behavior", module, *args)
        detector = self.strings["detector"]
        camera_rate_hz = 0.0
        if detector in PERCEPTION_MODELS:
            camera_rate_hz = CAMERA_RATE_HZ
            perception = self._start(
                "perception",
                "robot.perception.perception_process",
                "--model",
                PERCEPTION_MODELS[detector],
                "--seed",
                str(self.seed),
            )
            self._wait_ready(perception, "detector")
        self._wait_ready(control, f"-> {channels.JOINT_COMMAND}")
        self._wait_ready(estimator, f"-> {channels.ROBOT_STATE}")
        self._wait_ready(behavior, "hosting")
        self._start_sim("door", self.world, camera_rate_hz, LOCKSTEP_WAIT_S)
        progress = (time.monotonic(), self.metrics.last_truth_utime)
        ended_at_s: float | None = None
        events_checked_s = 0.0
        while judge.robot_time_s < duration_s:
            lc.handle_timeout(HANDLE_TIMEOUT_MS)
            if judge.succeeded or judge.fell or self.damping_reason:
                break
            if time.monotonic() - events_checked_s > EVENTS_PERIOD_S:
                events_checked_s = time.monotonic()
                new = self._read_events()
                if ended_at_s is None and any(e["event"] in ("stopped", "finished") for e in new):
                    ended_at_s = judge.robot_time_s
            if ended_at_s is not None and judge.robot_time_s - ended_at_s > STOPPED_GRACE_S:
                break
            progress = self._check_progress(progress)
        self.on_end()
