"""bin/scenario door end to end: sim, estimator, controller and behavior processes (slow)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[3]
pytestmark = pytest.mark.slow


def run_door(*params: str, seed: int) -> dict:
    command = [sys.executable, "-m", "robot.scenario.scenario_command", "door", "--json"]
    command += ["--seed", str(seed), "--param", "detector=ground_truth_scene"]
    for param in params:
        command += ["--param", param]
    completed = subprocess.run(
        command, cwd=REPO, capture_output=True, text=True, timeout=1500, check=False
    )
    lines = [line for line in completed.stdout.splitlines() if line.startswith("{")]
    assert lines, completed.stderr[-3000:]
    return json.loads(lines[-1])


def test_the_robot_recovers_a_missed_grasp_opens_a_left_push_door_and_walks_through(
    multicast: None,
) -> None:
    # one full-stack run covers both: the first grasp misses, the branch's own retry takes the
    # lever again, and the robot opens the door and walks through (one run, not two: each takes
    # minutes of the suite)
    result = run_door("hinge=LEFT", "opening=PUSH", "duration_s=120", "miss_first_grasp=1", seed=1)
    assert result["success"], result
    assert result["params"]["branch"] == "LEFT_PUSH"
    assert result["metrics"]["door_type_correct"] == 1.0 and result["metrics"]["fell"] == 0.0
    assert result["metrics"]["retries"] >= 1.0
    assert any("Unlatch (left push)" in line for line in result["failures"])
