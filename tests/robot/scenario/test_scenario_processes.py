"""bin/scenario end to end: pd_stand through the real sim, PD stand and estimator processes."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import uuid
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[3]
pytestmark = pytest.mark.slow


def processes_tagged(tag: str) -> list[int]:
    """Live processes whose environment holds ``tag`` (the harness's children inherit it)."""
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            environ = (entry / "environ").read_bytes()
            state = (entry / "stat").read_text().rsplit(")", 1)[1].split()[0]
        except (OSError, IndexError):
            continue
        if tag.encode() in environ and state != "Z":
            found.append(int(entry.name))
    return found


def test_pd_stand_succeeds_reports_json_and_leaves_no_child_running(multicast: None) -> None:
    tag = f"SCENARIO_TEST_TAG={uuid.uuid4().hex}"
    key, value = tag.split("=")
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "robot.scenario.scenario_command",
            "pd_stand",
            "--json",
            "--param",
            "duration_s=3",
        ],
        cwd=REPO,
        env={**os.environ, key: value},
        capture_output=True,
        text=True,
        timeout=180,
    )
    assert result.returncode == 0, result.stdout + result.stderr
    lines = [line for line in result.stdout.splitlines() if line.strip()]
    assert len(lines) == 1, result.stdout
    report = json.loads(lines[0])
    assert set(report) == {
        "scenario",
        "params",
        "success",
        "fell",
        "metrics",
        "robot_time_s",
        "wall_time_s",
    }
    assert report["scenario"] == "pd_stand" and report["success"] and not report["fell"]
    assert report["params"]["duration_s"] == 3.0
    assert report["robot_time_s"] == pytest.approx(3.0)
    metrics = report["metrics"]
    assert metrics["pelvis_height_min_m"] > 0.8
    assert metrics["estimator_position_error_max_m"] < 0.02
    assert metrics["estimator_orientation_error_max_deg"] < 1.0
    assert metrics["estimates_compared"] > 1000
    assert processes_tagged(tag) == []
