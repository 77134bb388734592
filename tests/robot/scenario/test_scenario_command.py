"""bin/scenario's arguments: unknown scenarios and parameters are refused with the valid names."""

from __future__ import annotations

import math

import pytest

from robot.scenario import SCENARIOS, ScenarioMetrics, scenario
from robot.scenario.scenario_command import isolated_command, main
from robot.scenario.scenario_errors import ScenarioParameterError, UnknownScenarioError


def test_an_unknown_scenario_lists_the_valid_ones_and_exits_2(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["pd_stnad"]) == 2
    error = capsys.readouterr().err
    assert (
        "unknown scenario 'pd_stnad'; valid: behavior, door_perception, hand_reach, pd_stand, "
        in error
    )


def test_an_unknown_parameter_lists_the_valid_ones_and_exits_2(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["pd_stand", "--param", "duraton_s=3"]) == 2
    error = capsys.readouterr().err
    assert "unknown parameter 'duraton_s' of scenario 'pd_stand'; valid: duration_s, " in error


def test_a_malformed_or_non_numeric_parameter_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["pd_stand", "--param", "duration_s"]) == 2
    assert "expected KEY=VALUE" in capsys.readouterr().err
    assert main(["pd_stand_push", "--param", "push_force_x_n=strong"]) == 2
    assert "must be a number" in capsys.readouterr().err


def test_parameters_override_defaults_and_are_checked() -> None:
    push = scenario("pd_stand_push")
    params = push.parameters({"push_force_x_n": "80", "duration_s": 12})
    assert params["push_force_x_n"] == 80.0 and params["duration_s"] == 12.0
    assert push.push(params) == (5.0, "pelvis", (80.0, 0.0, 0.0), 0.2)
    assert scenario("pd_stand").push(scenario("pd_stand").parameters({})) is None
    with pytest.raises(ScenarioParameterError, match="must be positive"):
        push.parameters({"duration_s": "0"})
    with pytest.raises(ScenarioParameterError, match="must be finite"):
        push.parameters({"push_time_s": "nan"})
    with pytest.raises(UnknownScenarioError):
        scenario("wlak")
    assert {"pd_stand", "pd_stand_push", "stand", "walk", "hand_reach"} <= set(SCENARIOS)


def test_an_impulse_push_is_spread_over_its_duration_towards_its_direction() -> None:
    push = scenario("stand_push")
    params = push.parameters({"push_direction_deg": "90", "push_impulse_n_s": "10"})
    spec = push.push(params)
    assert spec is not None and spec.duration_s == 0.1
    assert spec.force_in_world_n[0] == pytest.approx(0.0, abs=1e-9)
    assert spec.force_in_world_n[1] == pytest.approx(100.0)


def test_max_parameters_bound_their_metrics_and_damping_fails_a_run() -> None:
    walk = scenario("walk")
    params = walk.parameters({})
    good = {
        "pelvis_height_min_m": 0.9,
        "robot_time_s": params["duration_s"],
        "final_stance_position_error_m": 0.01,
        "final_stance_yaw_error_deg": 1.0,
        "controller_damping": 0.0,
    }
    assert walk.judge(params, good) == (True, False)
    assert walk.judge(params, {**good, "final_stance_position_error_m": 0.05}) == (False, False)
    assert walk.judge(params, {**good, "controller_damping": 1.0}) == (False, False)


def test_scenario_help_lists_every_parameter_with_its_meaning(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["walk", "--help"]) == 0
    out = capsys.readouterr().out
    assert "step_length_m=0.25  forward move of the mid-feet frame per step" in out
    assert "max_final_stance_position_error_m=0.03" in out


def test_the_push_scenario_also_requires_an_accurate_estimator() -> None:
    definition = scenario("pd_stand_push")
    params = definition.parameters({})
    metrics = {
        "robot_time_s": 20.0,
        "pelvis_height_min_m": 0.9,
        "estimator_position_error_max_m": 0.01,
        "estimator_orientation_error_max_deg": 0.5,
    }
    assert definition.judge(params, metrics) == (True, False)
    assert definition.judge(params, {**metrics, "estimator_position_error_max_m": 0.03})[0] is False
    assert definition.judge(params, {**metrics, "pelvis_height_min_m": 0.5}) == (False, True)
    assert definition.judge(params, {**metrics, "robot_time_s": 3.0})[0] is False


def test_metrics_match_estimates_to_ground_truth_in_either_order() -> None:
    from lcmtypes import ground_truth_t, robot_state_estimate_t

    def message(kind: type, utime: int, x_m: float, angle_rad: float) -> object:
        msg = kind()
        msg.utime = utime
        msg.pelvis_pose.position.x, msg.pelvis_pose.position.z = x_m, 0.9
        msg.pelvis_pose.orientation.w = math.cos(angle_rad / 2)
        msg.pelvis_pose.orientation.z = math.sin(angle_rad / 2)
        return msg

    metrics = ScenarioMetrics()
    metrics.add_truth(message(ground_truth_t, 0, 0.0, 0.0))
    metrics.add_estimate(message(robot_state_estimate_t, 0, 0.01, 0.0))
    metrics.add_estimate(message(robot_state_estimate_t, 2000, 0.0, math.radians(2.0)))
    metrics.add_truth(message(ground_truth_t, 2000, 0.0, 0.0))
    summary = metrics.summary()
    assert summary["estimates_compared"] == 2
    assert summary["estimator_position_error_max_m"] == pytest.approx(0.01)
    assert summary["estimator_orientation_error_max_deg"] == pytest.approx(2.0)
    assert summary["estimator_position_drift_m"] == pytest.approx(0.01)
    assert summary["robot_time_s"] == pytest.approx(0.002)


def test_isolated_reruns_itself_in_a_namespace_without_the_flag() -> None:
    command = isolated_command(["pd_stand", "--isolated", "--json"])
    assert command[:3] == ["unshare", "--net", "--map-root-user"]
    assert "ip route add 239.0.0.0/8 dev lo" in " ".join(command)
    assert command[-2:] == ["pd_stand", "--json"] and "--isolated" not in command
