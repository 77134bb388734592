"""The ``door`` scenario: its parameters, and the door world it draws from the seed."""

from __future__ import annotations

import math
from collections.abc import Mapping
from types import MappingProxyType

import numpy as np

from robot.scenario.scenario_definition import ScenarioDefinition, StringParameter
from robot.scenario.scenario_errors import ScenarioParameterError

DOOR_STACK = "door"
DOOR_TREE = "door/DoorTraversal.json"
BRANCHES: Mapping[str, str] = MappingProxyType(
    {
        "door/LeftPushDoor.json": "LEFT_PUSH",
        "door/LeftPullDoor.json": "LEFT_PULL",
        "door/RightPushDoor.json": "RIGHT_PUSH",
        "door/RightPullDoor.json": "RIGHT_PULL",
    }
)
"""The door branch files of the traversal and the door type each acts on."""
DETECTORS = ("sim_segmentation", "learned", "ground_truth_scene")
"""Where the door objects of the behavior scene come from: perception (``bin/perception``) with
the sim's segmentation render or the project's learned net, or ``ground_truth_scene``, a
development aid (``robot.scenario.ground_truth_door_scene``), never the default."""
PERCEPTION_MODELS = MappingProxyType(
    {"sim_segmentation": "sim_segmentation", "learned": "door_segmentation_net"}
)
"""The perception model each perceiving detector runs."""
CAMERA_RATE_HZ = 10.0
"""Head camera frames per second of robot time when perception runs."""
DRAWN = "drawn from the seed"
MAX_MISSED_GRASPS = 5
"""The most grasps ``miss_first_grasp`` makes miss."""

# what the seed draws, and from where: (low, high) of a uniform draw
DRAWS: Mapping[str, tuple[float, float]] = MappingProxyType(
    {
        "distance_m": (2.0, 3.0),
        "lateral_m": (-0.15, 0.15),
        "yaw_deg": (-10.0, 10.0),
        "heading_deg": (-15.0, 15.0),
        "width_m": (0.80, 0.95),
        "lever_height_m": (0.95, 1.10),
        "hinge_friction_nm": (0.25, 0.75),
        "closing_stiffness_nm_per_rad": (7.0, 13.0),
    }
)


def _check(params: Mapping[str, float]) -> None:
    for key, (low, high) in DRAWS.items():
        value = params[key]
        if not math.isnan(value) and not low <= value <= high:
            raise ScenarioParameterError(
                f"parameter {key!r} of scenario 'door' must be within [{low:g}, {high:g}] "
                f"(the issue's range), got {value:g}"
            )
    misses = params["miss_first_grasp"]
    if misses != int(misses) or not 0 <= misses <= MAX_MISSED_GRASPS:
        raise ScenarioParameterError(
            "parameter 'miss_first_grasp' of scenario 'door' is a whole number of grasps from 0 "
            f"to {MAX_MISSED_GRASPS}, got {misses:g}"
        )
    if not 0.0 <= params["start_open_deg"] <= 90.0:
        raise ScenarioParameterError(
            f"parameter 'start_open_deg' of scenario 'door' must be within [0, 90], got "
            f"{params['start_open_deg']:g}"
        )


DOOR_SCENARIO = ScenarioDefinition(
    name="door",
    description="DoorTraversal on the full multi-process stack; through the doorway by ground "
    "truth",
    defaults=MappingProxyType(
        {
            "duration_s": 180.0,
            "min_pelvis_height_m": 0.6,
            "start_open_deg": 0.0,
            "miss_first_grasp": 0.0,
            "settle_s": 1.0,
            **{key: math.nan for key in DRAWS},
        }
    ),
    stack=DOOR_STACK,
    help=MappingProxyType(
        {
            "hinge": "the door's hinge side as the robot sees it",
            "opening": "PUSH opens away from the robot, PULL toward it",
            "detector": "where the door objects come from: perception's sim_segmentation or "
            "learned model, or ground_truth_scene (a development aid: objects from the sim's "
            "ground truth; never the default)",
            "duration_s": "robot time the traversal may take [s]",
            "min_pelvis_height_m": "a true pelvis below this height means the robot fell [m]",
            "start_open_deg": "the panel's angle at the start; 0 is closed and latched [deg]",
            "miss_first_grasp": "N puts the door panel estimate 10 cm low for the first N "
            "grasps, so they miss: 1 exercises the branch's authored retry, 3 uses up its two "
            "retries (with any detector)",
            "settle_s": "robot time the controller balances before the behavior starts [s]",
            **{
                key: f"{DRAWN} within [{low:g}, {high:g}] unless given"
                for key, (low, high) in DRAWS.items()
            },
        }
    ),
    strings=MappingProxyType(
        {
            "hinge": StringParameter("LEFT", lambda: ("LEFT", "RIGHT"), "one of"),
            "opening": StringParameter("PUSH", lambda: ("PUSH", "PULL"), "one of"),
            "detector": StringParameter("sim_segmentation", lambda: DETECTORS, "one of"),
        }
    ),
    check=_check,
)


def draw_door(seed: int, params: Mapping[str, float]) -> dict[str, float]:
    """The drawn values of a run: each parameter of ``DRAWS`` not given, from the seed.

    The draws come in ``DRAWS`` order from one generator, so a value given by hand leaves the
    others as they were.
    """
    rng = np.random.default_rng(seed)
    drawn = {}
    for key, (low, high) in DRAWS.items():
        value = float(rng.uniform(low, high))
        drawn[key] = value if math.isnan(params[key]) else float(params[key])
    return drawn


def door_world_parameters(
    drawn: Mapping[str, float], strings: Mapping[str, str], start_open_deg: float
) -> dict[str, float | str]:
    """The door world's parameters for a run.

    The robot always starts at the origin facing +x; a start heading of h is the door placed as
    if the robot had turned by h: its position and yaw turned by -h about the robot.
    """
    heading = math.radians(drawn["heading_deg"])
    cos, sin = math.cos(-heading), math.sin(-heading)
    x, y = drawn["distance_m"], drawn["lateral_m"]
    return {
        "hinge": strings["hinge"],
        "opening": strings["opening"],
        "distance_m": cos * x - sin * y,
        "lateral_m": sin * x + cos * y,
        "yaw_deg": drawn["yaw_deg"] - drawn["heading_deg"],
        "pose_jitter_m": 0.0,
        "yaw_jitter_deg": 0.0,
        "width_m": drawn["width_m"],
        "lever_height_m": drawn["lever_height_m"],
        "hinge_friction_nm": drawn["hinge_friction_nm"],
        "closing_stiffness_nm_per_rad": drawn["closing_stiffness_nm_per_rad"],
        "start_open_deg": start_open_deg,
    }
