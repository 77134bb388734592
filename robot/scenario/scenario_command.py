"""``bin/scenario``: runs a named scenario on the multi-process stack and reports its metrics.

The ``behavior`` scenario runs a behavior tree in this process instead (``BehaviorScenario``).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys

from robot.process.private_network import (
    in_private_network,
    private_network_command,
    why_no_private_network,
)
from robot.scenario.behavior_scenario import BEHAVIOR_STACK, BehaviorScenario
from robot.scenario.door_perception_scenario import DOOR_PERCEPTION_STACK, DoorPerceptionScenario
from robot.scenario.door_scenario import DOOR_STACK
from robot.scenario.door_scenario_runner import DoorScenarioRunner
from robot.scenario.scenario_definition import ScenarioDefinition
from robot.scenario.scenario_errors import ScenarioError
from robot.scenario.scenario_registry import SCENARIOS, scenario
from robot.scenario.scenario_runner import ScenarioResult, ScenarioRunner

PROG = "scenario"


def parse_params(pairs: list[str]) -> dict[str, str]:
    """``KEY=VALUE`` pairs as a dict; raises ScenarioError on a malformed pair."""
    params: dict[str, str] = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or not key:
            raise ScenarioError(f"--param {pair!r}: expected KEY=VALUE")
        params[key] = value
    return params


def isolated_command(argv: list[str]) -> list[str]:
    """The command that re-runs this harness inside a private network namespace."""
    inner = [arg for arg in argv if arg != "--isolated"]
    return private_network_command(
        [sys.executable, "-m", "robot.scenario.scenario_command", *inner]
    )


def format_result(result: ScenarioResult) -> str:
    """The human-readable report."""
    verdict = "SUCCESS" if result.success else "FAILURE"
    lines = [
        f"scenario {result.scenario}: {verdict}{' (fell)' if result.fell else ''} after "
        f"{result.robot_time_s:.3f} s robot time in {result.wall_time_s:.1f} s wall time",
        "  params: "
        + ", ".join(
            f"{key}={value}" if isinstance(value, str) else f"{key}={value:g}"
            for key, value in result.params.items()
        ),
    ]
    for key, value in result.metrics.items():
        shown = "n/a" if math.isnan(value) else f"{value:.6g}"
        lines.append(f"  {key}: {shown}")
    for failure in result.failures:
        lines.append(f"  failure: {failure}")
    if result.error:
        lines.append(f"  error: {result.error}")
    return "\n".join(lines)


def scenario_help(definition: ScenarioDefinition) -> str:
    """The parameters of one scenario, with defaults and meanings."""
    lines = [
        f"usage: {PROG} {definition.name} [--param KEY=VALUE ...] [--seed N] [--json] [--isolated]",
        "",
        f"{definition.name}: {definition.description} (stack: {definition.stack})",
        "",
        "parameters:",
    ]
    for key, spec in definition.strings.items():
        meaning = definition.help.get(key, "")
        lines.append(f"  {key}={spec.default}" + (f"  {meaning}" if meaning else ""))
        lines.append(f"      {spec.what}: {', '.join(spec.choices())}")
    for key, value in definition.defaults.items():
        meaning = definition.help.get(key, "")
        lines.append(f"  {key}={value:g}" + (f"  {meaning}" if meaning else ""))
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """Run bin/scenario; exit 0 on success, 1 on failure, 2 on bad usage."""
    argv = list(sys.argv[1:] if argv is None else argv)
    listing = "\n".join(f"  {name}: {s.description}" for name, s in SCENARIOS.items())
    parser = argparse.ArgumentParser(
        prog=PROG,
        description=__doc__.split(": ", 1)[1],
        epilog=f"scenarios:\n{listing}",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("name", help="the scenario: " + ", ".join(SCENARIOS))
    parser.add_argument("--param", action="append", default=[], help="KEY=VALUE override")
    parser.add_argument("--seed", type=int, default=0, help="seed of the sim's world")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument(
        "--isolated", action="store_true", help="run inside a private network namespace"
    )
    named = [arg for arg in argv if not arg.startswith("-")]
    if named and named[0] in SCENARIOS and ("--help" in argv or "-h" in argv):
        print(scenario_help(SCENARIOS[named[0]]))
        return 0
    args = parser.parse_args(argv)
    try:
        definition = scenario(args.name)
        overrides = parse_params(args.param)
        params = definition.parameters(overrides)
        strings = definition.string_parameters(overrides)
    except ScenarioError as error:
        print(f"{PROG}: {error}", file=sys.stderr)
        return 2
    if args.isolated and not in_private_network():
        missing = why_no_private_network()
        if missing is not None:
            print(f"{PROG}: --isolated: {missing}", file=sys.stderr)
            return 2
        os.execvp("unshare", isolated_command(argv))
    try:
        if definition.stack == BEHAVIOR_STACK:
            result = BehaviorScenario(definition, params, strings, seed=args.seed).run()
        elif definition.stack == DOOR_STACK:
            result = DoorScenarioRunner(definition, params, strings, seed=args.seed).run()
        elif definition.stack == DOOR_PERCEPTION_STACK:
            result = DoorPerceptionScenario(definition, params, strings, seed=args.seed).run()
        else:
            result = ScenarioRunner(definition, params, seed=args.seed).run()
    except ScenarioError as error:
        print(f"{PROG}: {error}", file=sys.stderr)
        return 1
    if args.json:
        print(json.dumps(result.as_json()), flush=True)
    else:
        print(format_result(result), flush=True)
    return 0 if result.success else 1


if __name__ == "__main__":
    sys.exit(main())
