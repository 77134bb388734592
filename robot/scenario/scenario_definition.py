"""A named, parameterized scenario: its defaults, its push and how its metrics decide success."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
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
class StringParameter:
    """A scenario parameter whose value is a name, one of a set known when it is checked.

    Attributes:
        default: the value when none is given.
        choices: the valid values (called when a value is checked, e.g. the library's trees).
        what: what a value is, for messages (``"a tree of the behavior library"``).
    """

    default: str
    choices: Callable[[], Sequence[str]]
    what: str = "one of"


@dataclass(frozen=True)
class ScenarioDefinition:
    """What a scenario runs and how it is judged.

    A ``pd_stand`` or ``controller`` scenario runs the lockstep sim on the flat world and the
    estimator, with the PD stand or the whole-body controller (``stack``), as processes
    (``ScenarioRunner``); a ``behavior`` scenario runs a behavior tree in one process
    (``robot.scenario.behavior_scenario``). Its parameters are numbers (``defaults``) and names
    (``strings``, each checked against its choices); ``duration_s`` (robot time) and
    ``min_pelvis_height_m`` (below it the robot fell) are always present. A scenario with
    ``push_time_s`` sends a push on the pelvis: ``push_force_{x,y,z}_n`` for
    ``push_duration_s``, or ``push_impulse_n_s`` towards ``push_direction_deg`` (0 is +x, 90 is
    +y) spread over ``push_duration_s``. One with ``max_position_error_m`` /
    ``max_orientation_error_deg`` also requires the estimator to stay within them, and any
    ``max_<metric>`` parameter bounds that metric.

    Attributes:
        name: e.g. ``pd_stand``.
        description: one line for listings.
        defaults: parameter name to default value.
        stack: ``pd_stand``, ``controller`` or ``behavior``.
        commands: builds the commands sent at ``command_time_s`` from the latest ROBOT_STATE,
            and the targets the final ground truth is judged against; None sends nothing.
        help: parameter name to what it means, for ``bin/scenario NAME --help``.
        strings: the parameters whose values are names, by name.
        check: further checks of a numeric parameter set (e.g. that a flag is 0 or 1); raises
            ScenarioParameterError.
    """

    name: str
    description: str
    defaults: Mapping[str, float]
    stack: str = "pd_stand"
    commands: Callable[[Mapping[str, float], Any], Any] | None = None
    help: Mapping[str, str] = field(default_factory=lambda: MappingProxyType({}))
    strings: Mapping[str, StringParameter] = field(default_factory=lambda: MappingProxyType({}))
    check: Callable[[Mapping[str, float]], None] | None = None

    def parameters(self, overrides: Mapping[str, str | float]) -> dict[str, float]:
        """The numeric defaults with ``overrides`` applied, each checked.

        Overrides of string parameters are left to ``string_parameters``.

        Raises:
            ScenarioParameterError: an unknown name (the message lists the valid ones) or a value
                that is not a finite number, or a non-positive duration.
        """
        params = dict(self.defaults)
        for key, raw in overrides.items():
            if key in self.strings:
                continue
            if key not in self.defaults:
                raise ScenarioParameterError(
                    f"unknown parameter {key!r} of scenario {self.name!r}; valid: "
                    f"{', '.join(sorted([*self.defaults, *self.strings]))}"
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
        if self.check is not None:
            self.check(params)
        return params

    def string_parameters(self, overrides: Mapping[str, str | float]) -> dict[str, str]:
        """The string parameters' defaults with ``overrides`` applied, each checked.

        Overrides of numeric parameters are left to ``parameters``.

        Raises:
            ScenarioParameterError: a value that is not one of its parameter's choices (the
                message lists them).
        """
        values = {key: spec.default for key, spec in self.strings.items()}
        for key, raw in overrides.items():
            spec = self.strings.get(key)
            if spec is None:
                continue
            choices = list(spec.choices())
            if not isinstance(raw, str) or raw not in choices:
                raise ScenarioParameterError(
                    f"parameter {key!r} of scenario {self.name!r} must be {spec.what}, got "
                    f"{raw!r}; valid: {', '.join(choices)}"
                )
            values[key] = raw
        return values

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
