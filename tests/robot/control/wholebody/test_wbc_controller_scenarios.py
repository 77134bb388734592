"""bin/scenario on the full stack: sim, estimator and controller processes in lockstep."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[4]
pytestmark = pytest.mark.slow


@pytest.mark.parametrize(
    ("name", "params"),
    [
        ("walk", ["steps=4", "duration_s=8"]),
        ("turn_in_place", []),
        ("side_step", []),
        ("walk_backward", []),
        ("walk_push", ["push_direction_deg=90"]),
        ("stand_push", ["push_direction_deg=225"]),
        ("hand_reach", []),
        ("pose_body", []),
    ],
)
def test_controller_scenario_succeeds_against_ground_truth(
    multicast: None, name: str, params: list[str]
) -> None:
    command = [sys.executable, "-m", "robot.scenario.scenario_command", name, "--json"]
    for param in params:
        command += ["--param", param]
    completed = subprocess.run(
        command, cwd=REPO, capture_output=True, text=True, timeout=300, check=False
    )
    result = json.loads(completed.stdout.strip().splitlines()[-1])
    assert result["success"], result
    assert not result["fell"]
    metrics = result["metrics"]
    assert metrics["controller_damping"] == 0.0
    if "final_stance_position_error_m" in metrics:
        assert metrics["final_stance_position_error_m"] < 0.03
        assert metrics["final_stance_yaw_error_deg"] < 3.0
    assert metrics["real_time_factor"] > 0.0
