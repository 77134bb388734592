"""The bin/ commands a newcomer runs, started as processes from the clone."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def run(*command: str, cwd: Path = REPO) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [str(REPO / command[0]), *command[1:]],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=300,
    )


@pytest.mark.slow
def test_demo_runs_a_behavior_on_the_kinematic_robot_and_exits_zero() -> None:
    result = run("bin/demo", "--kinematic", "--quiet", "--tree", "gestures/Wave.json")
    assert result.returncode == 0, result.stdout + result.stderr
    assert "== gestures/Wave.json on the KINEMATIC robot" in result.stdout
    assert "succeeded (kinematic)" in result.stdout
    assert "1 of 1 behaviors succeeded on the kinematic robot" in result.stdout


@pytest.mark.slow
def test_demo_runs_on_the_dynamic_stack_by_default_and_exits_zero() -> None:
    result = run("bin/demo", "--quiet", "--tree", "gestures/Wave.json")
    assert result.returncode == 0, result.stdout + result.stderr
    assert "robot: the DYNAMIC stack (MuJoCo sim, state estimator" in result.stdout
    assert "== gestures/Wave.json on the DYNAMIC stack" in result.stdout
    assert "succeeded (dynamic)" in result.stdout
    assert "KINEMATIC" not in result.stdout
    assert "1 of 1 behaviors succeeded on the dynamic stack" in result.stdout


@pytest.mark.slow
def test_demo_explains_the_whole_library_and_exits_zero() -> None:
    result = run("bin/demo", "--explain", "--plans")
    assert result.returncode == 0, result.stdout + result.stderr
    assert "== explore/ExploreBuilding.json" in result.stdout
    assert "library files valid; 20 of 20 node types used" in result.stdout
    assert "Head up [NeckAction]" in result.stdout


@pytest.mark.slow
def test_behaviors_command_reports_a_bad_file_and_leaves_it_alone(tmp_path: Path) -> None:
    bad = tmp_path / "Bad.json"
    text = '{ "type" : "WaitActionDefinitoin", "name" : "x" }\n'
    bad.write_text(text)
    result = run("bin/behaviors", "validate", str(bad), cwd=tmp_path)
    assert result.returncode == 1
    assert f"{bad}: $.type: error: unknown node type 'WaitActionDefinitoin'; did you mean " \
        "'WaitActionDefinition'?" in result.stdout
    assert bad.read_text() == text


@pytest.mark.slow
def test_behaviors_format_check_passes_on_the_whole_library() -> None:
    result = run("bin/behaviors", "format", "--check")
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout == ""


def test_ci_runs_the_readme_test_command() -> None:
    readme = (REPO / "README.md").read_text()
    assert "bin/demo" in readme and "bin/test" in readme
    assert "bin/test" in (REPO / ".ci" / "run").read_text()

