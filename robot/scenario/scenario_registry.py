"""The scenarios ``bin/scenario`` knows, by name."""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

from robot.scenario.scenario_definition import ScenarioDefinition
from robot.scenario.scenario_errors import UnknownScenarioError

SCENARIOS: Mapping[str, ScenarioDefinition] = MappingProxyType(
    {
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
