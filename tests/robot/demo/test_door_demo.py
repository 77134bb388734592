"""bin/demo's door traversal: the variant, the lines it prints, and what it refuses."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from robot.demo.demo_command import main
from robot.demo.door_demo import (
    VARIANTS,
    DoorVariantError,
    describe_door,
    format_event,
    parse_variant,
    summary_lines,
    variant_for_seed,
)
from robot.scenario.door_scenario import DOOR_SCENARIO, draw_door
from robot.scenario.scenario_runner import ScenarioResult

REPO = Path(__file__).resolve().parents[3]


def test_a_door_variant_is_named_as_hinge_and_opening_in_any_case() -> None:
    assert parse_variant("left,push") == ("LEFT", "PUSH")
    assert parse_variant("RIGHT, PULL") == ("RIGHT", "PULL")
    with pytest.raises(DoorVariantError, match="valid: LEFT,PUSH, LEFT,PULL"):
        parse_variant("LEFT,SLIDE")


def test_seeds_draw_every_variant_and_the_same_seed_the_same_one() -> None:
    drawn = [variant_for_seed(seed) for seed in range(40)]
    assert set(drawn) == set(VARIANTS)
    assert drawn == [variant_for_seed(seed) for seed in range(40)]


def test_the_door_line_gives_the_draws_of_the_seed() -> None:
    params = DOOR_SCENARIO.parameters({})
    drawn = draw_door(5, params)
    line = describe_door("LEFT", "PUSH", 5, drawn)
    assert line.startswith("door: LEFT hinge, PUSH, closed and latched;")
    assert f"{drawn['width_m']:.2f} m wide" in line and "(seed 5)" in line


def test_events_print_with_their_robot_time_and_node_logs_by_name() -> None:
    started = {"time_s": 2.5, "event": "started", "path": "/Approach door/Head up"}
    assert format_event(started) == "   [   2.5 s] started   /Approach door/Head up"
    failed = {**started, "event": "failed", "message": "timed out"}
    assert format_event(failed).endswith("/Approach door/Head up: timed out")  # type: ignore[union-attr]
    logged = {
        "time_s": 9.0,
        "event": "log",
        "path": "/",
        "name": "door/DoorTraversal.json",
        "level": "INFO",
        "message": "perceived 'DoorFrame': LEFT hinge, PUSH, closed",
    }
    assert format_event(logged) == (
        "   [   9.0 s] door/DoorTraversal.json: INFO perceived 'DoorFrame': LEFT hinge, PUSH, "
        "closed"
    )
    assert format_event({"time_s": 1.0, "event": "finished", "path": "/"}) is None


def _result(success: bool, branch: str) -> ScenarioResult:
    return ScenarioResult(
        scenario="door",
        params={"branch": branch},
        success=success,
        fell=False,
        metrics={
            "retries": 1.0,
            "leaf_failures": 2.0,
            "max_hand_force_n": 104.4,
            "real_time_factor": 0.21,
        },
        robot_time_s=38.24,
        wall_time_s=180.0,
        error="" if success else "the behavior stopped at 40.0 s robot time",
        failures=[] if success else ["/LeftPushDoor.json/Reach lever at 30.0 s: timed out"],
    )


def test_the_summary_says_whether_the_branch_was_the_doors_type() -> None:
    lines = summary_lines(_result(True, "LEFT_PUSH"), "LEFT_PUSH")
    assert lines[0] == (
        "   through the door after 38.2 s of robot time (180 s on this host, real-time factor 0.21)"
    )
    assert lines[1].startswith("   acted on a LEFT_PUSH door (the door's type); 1 retries")
    wrong = summary_lines(_result(False, "RIGHT_PULL"), "LEFT_PUSH")
    assert "WRONG: the door is LEFT_PUSH" in wrong[1]
    assert wrong[2] == "   failure: /LeftPushDoor.json/Reach lever at 30.0 s: timed out"
    assert wrong[3] == "   why: the behavior stopped at 40.0 s robot time"


@pytest.mark.parametrize(
    "argv, said",
    [
        (["--door", "UP,PUSH"], "--door 'UP,PUSH' names no door"),
        (["--kinematic"], "--kinematic is for the --tree behaviors"),
    ],
)
def test_the_door_demo_refuses_what_it_cannot_run(
    argv: list[str], said: str, capsys: pytest.CaptureFixture[str]
) -> None:
    with pytest.raises(SystemExit) as exit_info:
        main(argv)
    assert exit_info.value.code == 2
    assert said in capsys.readouterr().err


@pytest.mark.slow
def test_the_door_demo_runs_the_stack_with_the_app_attached_and_tells_each_event(
    tmp_path: Path,
) -> None:
    # a few seconds of robot time: the stack starts, the traversal perceives the door and the
    # approach begins; the run ends at --limit, short of the door, and says so; the operator
    # app (on a virtual display) mirrors the stack's tree all along and writes its snapshot
    # while the stack still runs
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "robot.demo.demo_command",
            "--door",
            "LEFT,PUSH",
            "--seed",
            "5",
            "--detector",
            "ground_truth_scene",
            "--limit",
            "4",
            "--ui",
            "--ui-snapshot",
            str(tmp_path / "app"),
        ],
        cwd=REPO,
        env={key: value for key, value in os.environ.items() if key != "DISPLAY"},
        capture_output=True,
        text=True,
        timeout=600,
    )
    out = result.stdout
    assert result.returncode == 1, out + result.stderr
    assert "== door/DoorTraversal.json through a LEFT PUSH door (--door)" in out
    assert "door: LEFT hinge, PUSH, closed and latched;" in out
    assert (
        "door/DoorTraversal.json: INFO perceived 'DoorFrame': LEFT hinge, PUSH, closed; "
        "taking branch 'door/LeftPushDoor.json'" in out
    )
    assert "started   /Approach door/Head up" in out
    assert "NOT through the door after 4.0 s of robot time" in out
    assert "operator app: running (pid" in out
    state = json.loads((tmp_path / "app" / "state.json").read_text())
    assert state["connection"]["robot_id"] != 0, state["connection"]
    rows = {row["path"]: row for row in state["BehaviorTreePanel"]["rows"]}
    assert rows["/"]["type"] == "DoorTraversalDefinition"
    assert rows["/Approach door/Head up"]["status"] == "succeeded"
    assert "DoorFrame" in state["ScenePanel"]["objects"], state["ScenePanel"]
