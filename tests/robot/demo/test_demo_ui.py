"""bin/demo --ui: the operator app attached to the demo's robot over the operator link."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from robot.demo.demo_command import main

REPO = Path(__file__).resolve().parents[3]
NOD = {
    "type": "ActionSequenceDefinition",
    "name": "quick/Nod.json",
    "notes": "Nod once.",
    "children": [
        {
            "type": "NeckActionDefinition",
            "name": name,
            "notes": "",
            "children": [],
            "executeAfterAction": "Previous",
            "pitchInDegrees": pitch,
            "yawInDegrees": 0.0,
            "trajectoryDuration": 0.5,
        }
        for name, pitch in (("Head down", 20.0), ("Head up", 0.0))
    ],
}


def test_ui_snapshot_without_ui_is_refused(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exit_info:
        main(["--ui-snapshot", "somewhere"])
    assert exit_info.value.code == 2
    assert "--ui-snapshot is for --ui" in capsys.readouterr().err


def test_ui_without_an_operator_key_says_what_is_missing(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setenv("HUMANOID_OPERATOR_KEY", str(tmp_path / "no.key"))
    assert main(["--ui", "--kinematic", "--tree", "look/LookAround.json"]) == 2
    error = capsys.readouterr().err
    assert "--ui needs the operator link" in error and "no.key" in error


@pytest.mark.slow
def test_demo_ui_runs_the_app_against_the_demos_robot_on_a_virtual_display(
    two_networks_env: dict[str, str], tmp_path: Path
) -> None:
    if shutil.which("Xvfb") is None:
        pytest.skip("Xvfb is not installed (apt-get install xvfb): the app needs a display")
    library = tmp_path / "library"
    (library / "quick").mkdir(parents=True)
    (library / "quick" / "Nod.json").write_text(json.dumps(NOD, indent=2))
    snapshot = tmp_path / "snapshot"
    env = {**two_networks_env, "XDG_CONFIG_HOME": str(tmp_path / "config")}
    env.pop("DISPLAY", None)  # the demo gives the app a virtual display of its own
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "robot.demo.demo_command",
            "--ui",
            "--kinematic",
            "--quiet",
            "--library",
            str(library),
            "--tree",
            "quick/Nod.json",
            "--tree",
            "quick/Nod.json",
            "--ui-snapshot",
            str(snapshot),
        ],
        cwd=REPO,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    output = result.stdout + result.stderr
    assert result.returncode == 0, output
    assert "operator app: started on virtual display" in output
    assert "operator app: running (pid" in output and "operator app connected" in output
    assert "2 of 2 behaviors succeeded on the kinematic robot" in output, output
    state = json.loads((snapshot / "state.json").read_text())
    assert state["operator_link"]["accepted"] is True, state["operator_link"]
    assert state["connection"]["robot_id"] != 0
    rows = {row["path"]: row["status"] for row in state["BehaviorTreePanel"]["rows"]}
    assert rows["/Head down"] == rows["/Head up"] == "succeeded", rows
    processes = {row["process"] for row in state["SystemPanel"]["processes"]}
    assert {"behavior", "kinematic-robot", "operator"} <= processes
    assert (snapshot / "screenshot.png").stat().st_size > 1000
    assert not any(Path(f"/proc/{pid}").exists() for pid in _app_pids(output))


def _app_pids(output: str) -> list[int]:
    marker = "operator app: running (pid "
    return [
        int(line.split(marker)[1].split(")")[0]) for line in output.splitlines() if marker in line
    ]
