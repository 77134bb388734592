"""A named, parameterized scenario: its defaults, its push and how its metrics decide success."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, NamedTuple

from robot.scenario.scenario_errors import ScenarioParameterError


class PushSpec(NamedTuple):
    """A push the harness sends through SIM_CONTROL.

    Attributes:
        time_s: robot time at which it is sent [s].
        body_name: the body pushed.
        force_in_world_n: the force [N].
        duration_s: how long it acts [s].
    """

    time_s: float
    body_name: str
    force_in_world_n: tuple[float, float, float]
    duration_s: float


@dataclass(frozen=True)
class ScenarioDefinition:
    """What a scenario runs and how it is judged.

    Every scenario runs the lockstep sim on the flat world and the estimator, with the PD
    stand or the whole-body controller (``stack``). Its parameters are numbers;
    ``duration_s`` (robot time) and ``min_pelvis_height_m`` (below it the robot fell) are always
    present. A scenario with ``push_time_s`` sends a push on the pelvis: ``push_force_{x,y,z}_n``
    for ``push_duration_s``, or ``push_impulse_n_s`` towards ``push_direction_deg`` (0 is +x,
    90 is +y) spread over ``push_duration_s``. One with ``max_position_error_m`` /
    ``max_orientation_error_deg`` also requires the estimator to stay within them, and any
    ``max_<metric>`` parameter bounds that metric.

    Attributes:
        name: e.g. ``pd_stand``.
        description: one line for listings.
        defaults: parameter name to default value.
        stack: ``pd_stand`` or ``controller``.
        commands: builds the commands sent at ``command_time_s`` from the latest ROBOT_STATE,
            and the targets the final ground truth is judged against; None sends nothing.
        help: parameter name to what it means, for ``bin/scenario NAME --help``.
    """

    name: str
    description: str
    defaults: Mapping[str, float]
    stack: str = "pd_stand"
    commands: Callable[[Mapping[str, float], Any], Any] | None = None
    help: Mapping[str, str] = field(default_factory=lambda: MappingProxyType({}))

    def parameters(self, overrides: Mapping[str, str | float]) -> dict[str, float]:
        """The defaults with ``overrides`` applied, each checked.

        Raises:
            ScenarioParameterError: an unknown name (the message lists the valid ones) or a value
                that is not a finite number, or a non-positive duration.
        """
        params = dict(self.defaults)
        for key, raw in overrides.items():
            if key not in self.defaults:
                raise ScenarioParameterError(
                    f"unknown parameter {key!r} of scenario {self.name!r}; valid: "
                    f"{', '.join(sorted(self.defaults))}"
                )
            try:
                value = float(raw)
            except ValueError:
                raise ScenarioParameterError(
                    f"parameter {key!r} of scenario {self.name!r} must be a number, got {raw!r}"
                ) from None
            if not math.isfinite(value):
                raise ScenarioParameterError(
                    f"parameter {key!r} of scenario {self.name!r} must be finite, got {raw!r}"
                )
            params[key] = value
        if params["duration_s"] <= 0.0:
            raise ScenarioParameterError(
                f"duration_s of scenario {self.name!r} must be positive, got {params['duration_s']}"
            )
        return params

    @staticmethod
    def push(params: Mapping[str, float]) -> PushSpec | None:
        """The push of a parameter set, None without ``push_time_s``."""
        if "push_time_s" not in params:
            return None
        duration_s = params["push_duration_s"]
        if "push_impulse_n_s" in params:
            angle = math.radians(params["push_direction_deg"])
            magnitude_n = params["push_impulse_n_s"] / duration_s
            force = (magnitude_n * math.cos(angle), magnitude_n * math.sin(angle), 0.0)
        else:
            force = (params["push_force_x_n"], params["push_force_y_n"], params["push_force_z_n"])
        return PushSpec(params["push_time_s"], "pelvis", force, duration_s)

    @staticmethod
    def judge(params: Mapping[str, float], metrics: Mapping[str, float]) -> tuple[bool, bool]:
        """(success, fell) of a finished run's metrics."""
        fell = metrics["pelvis_height_min_m"] < params["min_pelvis_height_m"]
        success = not fell and metrics["robot_time_s"] >= params["duration_s"] - 1e-6
        if "max_position_error_m" in params:
            success = success and (
                metrics["estimator_position_error_max_m"] < params["max_position_error_m"]
            )
        if "max_orientation_error_deg" in params:
            success = success and (
                metrics["estimator_orientation_error_max_deg"] < params["max_orientation_error_deg"]
            )
        for key, limit in params.items():
            metric = key.removeprefix("max_")
            if key.startswith("max_") and metric in metrics:
                success = success and metrics[metric] <= limit
        if metrics.get("controller_damping", 0.0) > 0.0:
            success = False
        return success, fell
