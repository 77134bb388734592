"""Named, parameterized scenarios run on the multi-process stack with ground-truth metrics."""

from __future__ import annotations

from robot.scenario.scenario_definition import PushSpec, ScenarioDefinition
from robot.scenario.scenario_errors import (
    ScenarioError,
    ScenarioParameterError,
    UnknownScenarioError,
)
from robot.scenario.scenario_metrics import ScenarioMetrics
from robot.scenario.scenario_registry import SCENARIOS, scenario
from robot.scenario.scenario_runner import ScenarioResult, ScenarioRunner

__all__ = [
    "SCENARIOS",
    "PushSpec",
    "ScenarioDefinition",
    "ScenarioError",
    "ScenarioMetrics",
    "ScenarioParameterError",
    "ScenarioResult",
    "ScenarioRunner",
    "UnknownScenarioError",
    "scenario",
]
