"""``bin/door-perception-sweep``: door_perception over every door variant, opening and pose.

Runs the scenario for both hinge sides and both opening directions, closed, ajar and open, from
several robot poses (the seed draws the door's pose relative to the robot within the jitter,
and the distance varies), and prints per variant how often door type and hinge side were right
and the worst errors, then the same over all runs.
"""

from __future__ import annotations

import argparse
import itertools
import json
import sys
from collections.abc import Sequence

from robot.scenario.door_perception_scenario import DoorPerceptionScenario
from robot.scenario.scenario_registry import scenario

VARIANTS = tuple(itertools.product(("LEFT", "RIGHT"), ("PUSH", "PULL")))
OPEN_ANGLES_DEG = (0.0, 18.0, 50.0, 85.0)
DISTANCES_M = (1.5, 1.7, 1.9)
_ERRORS = (
    "open_angle_error_deg",
    "door_frame_position_error_m",
    "door_frame_yaw_error_deg",
    "lever_position_error_m",
)


def sweep(detector: str, poses: int, angles: Sequence[float], echo: bool = True) -> list[dict]:
    """One run per variant, open angle and pose; the rows of the result table."""
    definition = scenario("door_perception")
    rows = []
    for (hinge, opening), angle, pose in itertools.product(VARIANTS, angles, range(poses)):
        overrides = {
            "hinge": hinge,
            "opening": opening,
            "detector": detector,
            "open_angle_deg": str(angle),
            "distance_m": str(DISTANCES_M[pose % len(DISTANCES_M)]),
        }
        params = definition.parameters(overrides)
        strings = definition.string_parameters(overrides)
        result = DoorPerceptionScenario(definition, params, strings, seed=pose + 1).run()
        row = {
            "hinge": hinge,
            "opening": opening,
            "open_angle_deg": angle,
            "pose": pose,
            "success": result.success,
            "failures": result.failures,
            **{key: result.metrics.get(key) for key in ("door_type_correct", "hinge_side_correct")},
            **{key: result.metrics.get(key) for key in _ERRORS},
        }
        rows.append(row)
        if echo:
            print(json.dumps(row), flush=True)
    return rows


def table(rows: list[dict]) -> str:
    """Per variant and over all: runs, success, type and hinge right, worst errors."""
    lines = [
        "variant      runs  ok  type  hinge  angle_max  frame_max  yaw_max  lever_max",
    ]
    groups = {
        f"{h}_{o}": [r for r in rows if (r["hinge"], r["opening"]) == (h, o)] for h, o in VARIANTS
    }
    groups["all"] = rows
    for name, group in groups.items():
        if not group:
            continue

        def worst(key: str, group: list[dict] = group) -> str:
            values = [r[key] for r in group if r[key] is not None]
            return f"{max(values):.3f}" if values else "-"

        def share(key: str, group: list[dict] = group) -> str:
            return f"{sum(1 for r in group if r[key] == 1.0)}/{len(group)}"

        lines.append(
            f"{name:<12} {len(group):4} {sum(r['success'] for r in group):3}  "
            f"{share('door_type_correct'):>5} {share('hinge_side_correct'):>6}  "
            + "  ".join(f"{worst(key):>9}" for key in _ERRORS)
        )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """Run bin/door-perception-sweep; exit 0 when every run succeeded."""
    parser = argparse.ArgumentParser(
        prog="door-perception-sweep", description=__doc__.split(": ", 1)[1]
    )
    parser.add_argument("--detector", default="sim_segmentation", help="detection model")
    parser.add_argument("--poses", type=int, default=3, help="robot poses per case")
    parser.add_argument(
        "--angles", default=",".join(f"{a:g}" for a in OPEN_ANGLES_DEG), help="open angles [deg]"
    )
    parser.add_argument(
        "--table-of", metavar="FILE", help="print the table of the JSON rows a sweep printed"
    )
    args = parser.parse_args(argv)
    if args.table_of:
        with open(args.table_of, encoding="utf-8") as lines:
            saved = [json.loads(line) for line in lines if line.startswith("{")]
        print(table(saved))
        return 0 if all(r["success"] for r in saved) else 1
    angles = [float(a) for a in args.angles.split(",")]
    rows = sweep(args.detector, args.poses, angles)
    print(table(rows), flush=True)
    return 0 if all(r["success"] for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
