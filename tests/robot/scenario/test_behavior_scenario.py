"""The behavior scenario: its string and numeric parameters, and a library tree run in-process."""

from __future__ import annotations

import json

import pytest

from robot.scenario import scenario
from robot.scenario.behavior_scenario import BEHAVIOR_SCENARIO, BehaviorScenario
from robot.scenario.scenario_command import format_result, main
from robot.scenario.scenario_errors import ScenarioParameterError


def test_the_tree_defaults_to_look_around_and_takes_any_library_tree() -> None:
    definition = scenario("behavior")
    assert definition is BEHAVIOR_SCENARIO and definition.stack == "behavior"
    assert definition.string_parameters({}) == {"tree": "look/LookAround.json"}
    overrides = {"tree": "walk/WalkSquare.json", "kinematic": "1"}
    assert definition.string_parameters(overrides) == {"tree": "walk/WalkSquare.json"}
    params = definition.parameters(overrides)
    assert params["kinematic"] == 1.0 and params["duration_s"] == 120.0
    assert "tree" not in params


def test_a_tree_not_in_the_library_is_refused_listing_the_library(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["behavior", "--param", "tree=look/LookAroud.json"]) == 2
    error = capsys.readouterr().err
    assert (
        "parameter 'tree' of scenario 'behavior' must be a tree of the behavior library, got "
        "'look/LookAroud.json'; valid: door/DoorTraversal.json, " in error
    )
    assert "look/LookAround.json" in error and "walk/WalkSquare.json" in error


def test_flags_must_be_0_or_1_and_names_are_checked(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["behavior", "--param", "kinematic=2"]) == 2
    assert "parameter 'kinematic' of scenario 'behavior' must be 0 or 1, got 2" in (
        capsys.readouterr().err
    )
    assert main(["behavior", "--param", "trees=look/LookAround.json"]) == 2
    assert (
        "unknown parameter 'trees' of scenario 'behavior'; valid: duration_s, kinematic, "
        "min_pelvis_height_m, osqp, settle_s, tree" in capsys.readouterr().err
    )
    with pytest.raises(ScenarioParameterError, match="'settle_s' .* must not be negative"):
        BEHAVIOR_SCENARIO.parameters({"settle_s": "-1"})
    with pytest.raises(ScenarioParameterError, match="must be a number"):
        BEHAVIOR_SCENARIO.parameters({"duration_s": "long"})


def test_numeric_scenarios_refuse_a_tree(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["stand", "--param", "tree=look/LookAround.json"]) == 2
    assert "unknown parameter 'tree' of scenario 'stand'" in capsys.readouterr().err


def test_help_documents_every_parameter_and_the_library_trees(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["behavior", "--help"]) == 0
    out = capsys.readouterr().out
    assert "usage: scenario behavior [--param KEY=VALUE ...]" in out
    assert "  tree=look/LookAround.json  the behavior to run" in out
    assert "a tree of the behavior library: door/DoorTraversal.json, " in out
    for key in BEHAVIOR_SCENARIO.defaults:
        assert f"  {key}=" in out
    assert "kinematic=0  1 runs on the kinematic robot instead of the dynamic stack" in out


@pytest.mark.slow
def test_a_kinematic_run_reports_its_leaves_and_time(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["behavior", "--param", "tree=gestures/Wave.json", "--param", "kinematic=1"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("scenario behavior: SUCCESS after ")
    assert "params: tree=gestures/Wave.json, duration_s=120, " in out
    assert "  leaves: 8" in out and "controller_damping" not in out


@pytest.mark.slow
def test_a_run_past_its_duration_fails_and_says_so() -> None:
    params = BEHAVIOR_SCENARIO.parameters({"kinematic": "1", "duration_s": "2"})
    result = BehaviorScenario(BEHAVIOR_SCENARIO, params, {"tree": "look/LookAround.json"}).run()
    assert not result.success and not result.fell
    assert result.failures == ["not finished after 2 s of robot time"]
    assert 2.0 <= result.robot_time_s < 2.1
    assert "  failure: not finished after 2 s of robot time" in format_result(result)
    assert json.loads(json.dumps(result.as_json()))["failures"] == result.failures


@pytest.mark.slow
def test_look_around_succeeds_on_the_dynamic_stack(
    capsys: pytest.CaptureFixture[str],
) -> None:
    code = main(["behavior", "--param", "tree=look/LookAround.json", "--json"])
    result = json.loads(capsys.readouterr().out)
    assert result["scenario"] == "behavior"
    assert result["params"]["tree"] == "look/LookAround.json" and result["params"]["kinematic"] == 0
    metrics = result["metrics"]
    assert metrics["leaves"] == 9 and metrics["controller_damping"] == 0
    assert metrics["sim_command_timeouts"] == 0
    assert metrics["pelvis_height_min_m"] > 0.8 and not result["fell"]
    assert 0.0 < metrics["real_time_factor"] and result["robot_time_s"] > 1.0
    assert code == 0 and metrics["leaf_starts"] == 9 and "failures" not in result
