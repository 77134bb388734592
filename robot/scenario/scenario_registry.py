"""The scenarios ``bin/scenario`` knows, by name."""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

from robot.scenario.behavior_scenario import BEHAVIOR_SCENARIO
from robot.scenario.controller_scenarios import (
    hand_reach_commands,
    pose_body_commands,
    stand_commands,
    walk_commands,
)
from robot.scenario.door_perception_scenario import DOOR_PERCEPTION_SCENARIO
from robot.scenario.door_scenario import DOOR_SCENARIO
from robot.scenario.scenario_definition import ScenarioDefinition
from robot.scenario.scenario_errors import UnknownScenarioError

_COMMON_HELP = {
    "duration_s": "robot time the scenario runs [s]",
    "min_pelvis_height_m": "a true pelvis below this height means the robot fell [m]",
    "command_time_s": "robot time at which the commands are sent [s]",
    "osqp": "1 runs the controller with OSQP instead of quadprog",
    "push_time_s": "robot time of the push [s]",
    "push_impulse_n_s": "the push's impulse [N s]",
    "push_direction_deg": "direction the pelvis is pushed towards, 0 = +x, 90 = +y [deg]",
    "push_duration_s": "how long the push's force acts [s]",
    "steps": "footsteps, the closing step not counted [-]",
    "step_length_m": "forward move of the mid-feet frame per step, negative walks back [m]",
    "step_width_m": "sideways move of the mid-feet frame per step, positive to the left [m]",
    "turn_per_step_deg": "turn per step, positive to the left [deg]",
    "swing_duration_s": "single-support time per step [s]",
    "transfer_duration_s": "double-support time before each step [s]",
    "target_dx_m": "palm target offset along the mid-feet frame's x [m]",
    "target_dy_m": "palm target offset along its y [m]",
    "target_dz_m": "palm target offset along its z [m]",
    "motion_duration_s": "duration of the commanded trajectory [s]",
    "chest_yaw_deg": "chest yaw from the mid-feet heading [deg]",
    "chest_pitch_deg": "chest pitch, positive leans forward [deg]",
    "pelvis_height_change_m": "pelvis height change [m]",
    "neck_yaw_deg": "neck yaw [deg]",
    "neck_pitch_deg": "neck pitch [deg]",
}
_STANCE_LIMITS = {
    "max_final_stance_position_error_m": 0.03,
    "max_final_stance_yaw_error_deg": 3.0,
}
_BASE = {"min_pelvis_height_m": 0.6, "command_time_s": 1.0, "osqp": 0.0}
_PUSH = {
    "push_time_s": 2.0,
    "push_impulse_n_s": 10.0,
    "push_direction_deg": 0.0,
    "push_duration_s": 0.1,
}
_WALK = {
    "steps": 10.0,
    "step_length_m": 0.25,
    "step_width_m": 0.0,
    "turn_per_step_deg": 0.0,
    "swing_duration_s": 0.7,
    "transfer_duration_s": 0.25,
}


def _controller(
    name: str, description: str, commands: object, **defaults: float
) -> ScenarioDefinition:
    values = {**_BASE, **defaults}
    help_texts = {key: _COMMON_HELP.get(key, "") for key in values}
    for key in values:
        if key.startswith("max_"):
            help_texts[key] = f"success needs {key.removeprefix('max_')} at most this"
    return ScenarioDefinition(
        name=name,
        description=description,
        defaults=MappingProxyType(values),
        stack="controller",
        commands=commands,  # type: ignore[arg-type]
        help=MappingProxyType(help_texts),
    )


SCENARIOS: Mapping[str, ScenarioDefinition] = MappingProxyType(
    {
        "stand": _controller(
            "stand",
            "the controller balances; the feet stay put",
            stand_commands,
            duration_s=60.0,
            **_STANCE_LIMITS,
        ),
        "stand_push": _controller(
            "stand_push",
            "a push on the pelvis while standing",
            stand_commands,
            duration_s=6.0,
            **_PUSH,
        ),
        "walk": _controller(
            "walk",
            "walks footsteps; final stance against the commanded",
            walk_commands,
            duration_s=14.0,
            **_WALK,
            **_STANCE_LIMITS,
        ),
        "turn_in_place": _controller(
            "turn_in_place",
            "turns 90 deg in place",
            walk_commands,
            duration_s=10.0,
            **{**_WALK, "steps": 6.0, "step_length_m": 0.0, "turn_per_step_deg": 15.0},
            **_STANCE_LIMITS,
        ),
        "side_step": _controller(
            "side_step",
            "steps sideways",
            walk_commands,
            duration_s=9.0,
            **{**_WALK, "steps": 5.0, "step_length_m": 0.0, "step_width_m": 0.1},
            **_STANCE_LIMITS,
        ),
        "walk_backward": _controller(
            "walk_backward",
            "walks backwards",
            walk_commands,
            duration_s=9.0,
            **{**_WALK, "steps": 5.0, "step_length_m": -0.2},
            **_STANCE_LIMITS,
        ),
        "walk_push": _controller(
            "walk_push",
            "a push mid-swing while walking",
            walk_commands,
            duration_s=10.0,
            **{**_WALK, "steps": 6.0},
            **{**_PUSH, "push_time_s": 2.7},
            **_STANCE_LIMITS,
        ),
        "hand_reach": _controller(
            "hand_reach",
            "the left palm reaches a target while balancing",
            hand_reach_commands,
            duration_s=6.0,
            target_dx_m=0.15,
            target_dy_m=0.0,
            target_dz_m=0.15,
            motion_duration_s=2.0,
            max_hand_position_error_m=0.02,
            max_hand_orientation_error_deg=3.0,
        ),
        "pose_body": _controller(
            "pose_body",
            "chest, pelvis and neck targets together while balancing",
            pose_body_commands,
            duration_s=6.0,
            chest_yaw_deg=20.0,
            chest_pitch_deg=10.0,
            pelvis_height_change_m=-0.05,
            neck_yaw_deg=30.0,
            neck_pitch_deg=15.0,
            motion_duration_s=2.0,
            max_chest_orientation_error_deg=3.0,
            max_pelvis_height_error_m=0.02,
            max_neck_joint_error_deg=3.0,
        ),
        "pd_stand": ScenarioDefinition(
            name="pd_stand",
            description="the joint-PD stand holds the robot up; estimator against ground truth",
            defaults=MappingProxyType({"duration_s": 10.0, "min_pelvis_height_m": 0.8}),
        ),
        "pd_stand_push": ScenarioDefinition(
            name="pd_stand_push",
            description="the PD stand is pushed on the pelvis; the estimator must stay accurate",
            defaults=MappingProxyType(
                {
                    "duration_s": 20.0,
                    "min_pelvis_height_m": 0.8,
                    "push_time_s": 5.0,
                    "push_force_x_n": 60.0,
                    "push_force_y_n": 0.0,
                    "push_force_z_n": 0.0,
                    "push_duration_s": 0.2,
                    "max_position_error_m": 0.02,
                    "max_orientation_error_deg": 1.0,
                }
            ),
        ),
        "behavior": BEHAVIOR_SCENARIO,
        "door": DOOR_SCENARIO,
        "door_perception": DOOR_PERCEPTION_SCENARIO,
    }
)


def scenario(name: str) -> ScenarioDefinition:
    """The scenario of a name.

    Raises:
        UnknownScenarioError: no such scenario; the message lists the valid names.
    """
    if name not in SCENARIOS:
        raise UnknownScenarioError(
            f"unknown scenario {name!r}; valid: {', '.join(sorted(SCENARIOS))}"
        )
    return SCENARIOS[name]
