"""bin/scenario door end to end: sim, estimator, controller and behavior processes (slow)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import lcm
import pytest

REPO = Path(__file__).resolve().parents[3]
pytestmark = pytest.mark.slow


@pytest.fixture
def multicast() -> None:
    try:
        lcm.LCM("udpm://239.255.76.67:7799?ttl=0")
    except RuntimeError as error:
        pytest.skip(
            f"no LCM multicast here ({error}); bin/test runs the suite in a private network "
            "namespace with a route for 239.0.0.0/8"
        )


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


def test_a_left_push_door_runs_its_branch_and_unlatches_on_the_full_stack(
    multicast: None,
) -> None:
    result = run_door("hinge=LEFT", "opening=PUSH", "duration_s=60", seed=1)
    assert result["params"]["branch"] == "LEFT_PUSH"
    assert result["metrics"]["door_type_correct"] == 1.0
    assert result["metrics"]["real_time_factor"] > 0.0
    started = result.get("failures", [])
    assert not any("Retries left" in line for line in started), started
