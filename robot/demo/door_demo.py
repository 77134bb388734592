"""``bin/demo``'s main job: the door traversal on the full multi-process stack, told as it goes.

It is the ``door`` scenario (``bin/scenario door``): sim, estimator, whole-body controller,
perception and the behavior process each run separately over loopback multicast in lockstep,
and ``door/DoorTraversal.json`` finds the door with the robot's own perception, takes the
branch for the door type it perceived, opens the door and walks through. Ground truth judges
the run. The door variant (hinge side and opening) is drawn from the seed unless given; the
door's placement, size, lever height, friction and spring are drawn from the seed as the
scenario draws them. While it runs, each leaf event and each message a node logs (among them
what the traversal perceived and which branch it takes) is printed with its robot time.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from robot.scenario.door_scenario import DOOR_SCENARIO, draw_door
from robot.scenario.door_scenario_runner import DoorScenarioRunner
from robot.scenario.scenario_runner import ScenarioResult

VARIANTS = (("LEFT", "PUSH"), ("LEFT", "PULL"), ("RIGHT", "PUSH"), ("RIGHT", "PULL"))
"""The four door types: hinge side as the robot sees it, and which way the door opens."""
DEFAULT_DETECTOR = "sim_segmentation"
"""Perception's model for the demo: the sim's segmentation render of the head camera."""
_SHOWN_EVENTS = ("started", "succeeded", "failed", "log")


class DoorVariantError(ValueError):
    """A ``--door`` value that names no door variant."""


def parse_variant(text: str) -> tuple[str, str]:
    """``HINGE,OPENING`` (case-insensitive) as a variant of ``VARIANTS``.

    Raises:
        DoorVariantError: anything else; the message lists the four.
    """
    hinge, _, opening = text.upper().replace(" ", "").partition(",")
    if (hinge, opening) not in VARIANTS:
        valid = ", ".join(f"{h},{o}" for h, o in VARIANTS)
        raise DoorVariantError(f"--door {text!r} names no door; valid: {valid}")
    return hinge, opening


def variant_for_seed(seed: int) -> tuple[str, str]:
    """The door variant a seed draws (its own generator: the door's other draws are the
    scenario's, from the same seed)."""
    return VARIANTS[int(np.random.default_rng([seed, 1]).integers(len(VARIANTS)))]


def describe_door(hinge: str, opening: str, seed: int, drawn: Mapping[str, float]) -> str:
    """One line on the door this run gets."""
    side = "left" if drawn["lateral_m"] > 0 else "right"
    return (
        f"door: {hinge} hinge, {opening}, closed and latched; {drawn['distance_m']:.2f} m ahead, "
        f"{abs(drawn['lateral_m']):.2f} m to the {side}, turned {drawn['yaw_deg']:+.1f} deg, the "
        f"robot's heading off by {drawn['heading_deg']:+.1f} deg; {drawn['width_m']:.2f} m wide, "
        f"lever at {drawn['lever_height_m']:.2f} m (seed {seed})"
    )


def format_event(event: Mapping[str, Any]) -> str | None:
    """A behavior event as a line of the demo, or None for one it does not show."""
    kind = event["event"]
    if kind not in _SHOWN_EVENTS:
        return None
    stamp = f"   [{event['time_s']:6.1f} s]"
    if kind == "log":
        return f"{stamp} {event.get('name') or event['path']}: {event['level']} {event['message']}"
    line = f"{stamp} {kind:<9} {event['path']}"
    if kind == "failed" and event.get("message"):
        line += f": {event['message']}"
    return line


def summary_lines(result: ScenarioResult, expected: str) -> list[str]:
    """What the run came to: the verdict, what was perceived and acted on, the figures."""
    metrics = result.metrics
    branch = str(result.params.get("branch", "NONE"))
    if branch == "NONE":
        acted = "no door branch ran"
    else:
        right = "the door's type" if branch == expected else f"WRONG: the door is {expected}"
        acted = f"acted on a {branch} door ({right})"
    verdict = "through the door" if result.success else "NOT through the door"
    rtf = metrics.get("real_time_factor", math.nan)
    lines = [
        f"   {verdict} after {result.robot_time_s:.1f} s of robot time "
        f"({result.wall_time_s:.0f} s on this host, real-time factor {rtf:.2f})",
        f"   {acted}; {metrics['retries']:.0f} retries, {metrics['leaf_failures']:.0f} leaf "
        f"failures, most force on a hand {metrics['max_hand_force_n']:.0f} N"
        + (", the robot FELL" if result.fell else ""),
    ]
    lines += [f"   failure: {failure}" for failure in result.failures]
    if result.error:
        lines.append(f"   why: {result.error}")
    return lines


def run_door(
    hinge: str,
    opening: str,
    seed: int,
    *,
    detector: str = DEFAULT_DETECTOR,
    limit_s: float | None = None,
    echo: Callable[[str], None] = print,
    on_end: Callable[[], None] = lambda: None,
) -> ScenarioResult:
    """Runs one traversal, printing the door, each event as it comes, and the summary;
    ``on_end`` runs when the traversal is judged, while the stack still runs."""
    overrides: dict[str, str | float] = {"hinge": hinge, "opening": opening, "detector": detector}
    if limit_s is not None:
        overrides["duration_s"] = limit_s
    params = DOOR_SCENARIO.parameters(overrides)
    strings = DOOR_SCENARIO.string_parameters(overrides)
    echo(describe_door(hinge, opening, seed, draw_door(seed, params)))
    echo(
        f"detector: {detector}; every process separate over loopback multicast, in lockstep; "
        f"at most {params['duration_s']:g} s of robot time"
    )

    def on_event(event: dict[str, Any]) -> None:
        line = format_event(event)
        if line is not None:
            echo(line)

    runner = DoorScenarioRunner(
        DOOR_SCENARIO, params, strings, seed=seed, on_event=on_event, on_end=on_end
    )
    result = runner.run()
    for line in summary_lines(result, f"{hinge}_{opening}"):
        echo(line)
    return result
