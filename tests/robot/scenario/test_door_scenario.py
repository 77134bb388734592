"""Tests of the door scenario's parameters, draws and world."""

from __future__ import annotations

import math

import pytest

from robot.scenario.door_scenario import (
    DOOR_SCENARIO,
    DRAWS,
    door_world_parameters,
    draw_door,
)
from robot.scenario.door_scenario_runner import DoorScenarioRunner
from robot.scenario.scenario_errors import ScenarioParameterError


def test_draws_come_from_the_seed_within_the_issue_ranges() -> None:
    params = DOOR_SCENARIO.parameters({})
    for seed in range(20):
        drawn = draw_door(seed, params)
        assert drawn == draw_door(seed, params)
        for key, (low, high) in DRAWS.items():
            assert low <= drawn[key] <= high
    assert draw_door(1, params) != draw_door(2, params)


def test_a_given_value_replaces_its_draw_and_leaves_the_others() -> None:
    drawn = draw_door(3, DOOR_SCENARIO.parameters({}))
    given = draw_door(3, DOOR_SCENARIO.parameters({"width_m": "0.9"}))
    assert given["width_m"] == 0.9
    assert {k: v for k, v in given.items() if k != "width_m"} == {
        k: v for k, v in drawn.items() if k != "width_m"
    }


def test_values_outside_the_ranges_and_bad_flags_are_refused() -> None:
    with pytest.raises(ScenarioParameterError, match="width_m.*0.8, 0.95"):
        DOOR_SCENARIO.parameters({"width_m": "1.2"})
    with pytest.raises(ScenarioParameterError, match="miss_first_grasp"):
        DOOR_SCENARIO.parameters({"miss_first_grasp": "1.5"})
    with pytest.raises(ScenarioParameterError, match="miss_first_grasp.*0 to 5"):
        DOOR_SCENARIO.parameters({"miss_first_grasp": "6"})
    with pytest.raises(ScenarioParameterError, match="detector.*ground_truth_scene"):
        DOOR_SCENARIO.string_parameters({"detector": "yolo"})


def test_a_start_heading_turns_the_door_about_the_robot() -> None:
    drawn = {**draw_door(0, DOOR_SCENARIO.parameters({})), "lateral_m": 0.0, "yaw_deg": 0.0}
    drawn["heading_deg"], drawn["distance_m"] = 10.0, 2.0
    world = door_world_parameters(drawn, {"hinge": "LEFT", "opening": "PUSH"}, 0.0)
    # the door is now 10 degrees to the robot's right and turned to face it
    assert math.degrees(math.atan2(world["lateral_m"], world["distance_m"])) == pytest.approx(-10)
    assert math.hypot(world["distance_m"], world["lateral_m"]) == pytest.approx(2.0)
    assert world["yaw_deg"] == pytest.approx(-10.0)
    assert world["pose_jitter_m"] == 0.0 and world["yaw_jitter_deg"] == 0.0


def test_the_default_detector_runs_the_plain_behavior_process() -> None:
    params = DOOR_SCENARIO.parameters({})
    runner = DoorScenarioRunner(DOOR_SCENARIO, params, DOOR_SCENARIO.string_parameters({}), seed=0)
    module, args = runner._behavior_command()
    assert module == "robot.behavior.behavior_command" and "--automatic-after" in args
    assert "--miss-grasps" not in args
    runner._logs.cleanup()


def test_a_missed_grasp_on_the_perception_path_runs_the_miss_harness() -> None:
    params = DOOR_SCENARIO.parameters({"miss_first_grasp": "3"})
    runner = DoorScenarioRunner(DOOR_SCENARIO, params, DOOR_SCENARIO.string_parameters({}), seed=0)
    module, args = runner._behavior_command()
    assert module == "robot.scenario.grasp_miss_behavior_process"
    assert args[args.index("--miss-grasps") + 1] == "3" and "--door" not in args
    runner._logs.cleanup()


def test_ground_truth_scene_runs_the_harness_with_the_drawn_door() -> None:
    params = DOOR_SCENARIO.parameters({"miss_first_grasp": "1"})
    strings = DOOR_SCENARIO.string_parameters({"detector": "ground_truth_scene", "hinge": "RIGHT"})
    runner = DoorScenarioRunner(DOOR_SCENARIO, params, strings, seed=4)
    module, args = runner._behavior_command()
    assert module == "robot.scenario.ground_truth_behavior_process"
    assert "hinge=RIGHT" in args and f"width_m={runner.drawn['width_m']}" in args
    assert args[args.index("--miss-grasps") + 1] == "1"
    runner._logs.cleanup()


def test_the_result_names_the_branch_the_failed_leaves_and_the_caught_retries() -> None:
    params = DOOR_SCENARIO.parameters({})
    strings = DOOR_SCENARIO.string_parameters({"detector": "ground_truth_scene"})
    runner = DoorScenarioRunner(DOOR_SCENARIO, params, strings, seed=0)
    branch = "/door/LeftPushDoor.json/Unlatch (left push)"
    events = [
        {"time_s": 1.0, "event": "started", "path": "/Identify door/Look at door"},
        {"time_s": 9.0, "event": "started", "path": f"{branch}/Grasp and turn lever/Reach"},
        {"time_s": 12.0, "event": "failed", "path": f"{branch}/Door moved", "message": "no"},
        {"time_s": 12.1, "event": "started", "path": f"{branch}/Let go of lever (left push)"},
        {
            "time_s": 14.0,
            "event": "started",
            "path": f"{branch}/Retry grasp (left push)",
            "type": "GotoNodeDefinition",
        },
        {"time_s": 30.0, "event": "failed", "path": f"{branch}/Retries left (left push)"},
        {"time_s": 30.0, "event": "stopped", "path": "/"},
    ]
    result = runner._result(events, "", 60.0)
    runner._logs.cleanup()
    assert result.params["branch"] == "LEFT_PUSH" and result.metrics["door_type_correct"] == 1.0
    assert result.metrics["leaf_failures"] == 2.0 and result.metrics["retries"] == 1.0
    assert result.failures[0] == f"{branch}/Door moved at 12.0 s: no"
    assert not result.success and "stopped at 30.0 s" in result.error
