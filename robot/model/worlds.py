"""Worlds by name: the humanoid merged with a floor, light and the objects of a scenario.

The robot stands at the origin facing +x. Every world geom has a name for segmentation
(``floor``, ``door_panel``, ``door_lever``, ``door_frame_*``, ``table_top``, ``cup``, ``box``) and
world geoms collide with the robot and with each other (contype 1, conaffinity 3), the robot's
geoms do not collide among themselves (contype 2, conaffinity 1).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Callable, Mapping
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numpy as np

from robot.model.door_geometry import (
    DOOR_HEIGHT_M,
    FRAME_DEPTH_M,
    LEVER_LENGTH_M,
    LEVER_STANDOFF_M,
    PANEL_GAP_M,
    PANEL_THICKNESS_M,
    POST_WIDTH_M,
    STOP_LIP_M,
    door_layout,
    hinge_sign,
    opening_sign,
)
from robot.model.door_latch import (
    DOOR_HINGE_JOINT,
    DOOR_INITIAL_ANGLE_NUMERIC,
    DOOR_LATCH_EQUALITY,
    DOOR_LEVER_JOINT,
    DOOR_LEVER_RELEASE_ANGLE_NUMERIC,
    DOOR_LEVER_RELEASE_ANGLE_RAD,
    DOOR_OPEN_LIMIT_RAD,
)
from robot.model.model_errors import RobotModelError, UnknownNameError
from robot.model.robot_description import HUMANOID_MJCF_PATH

_WORLD_GEOM = {"contype": "1", "conaffinity": "3"}

Builder = Callable[[ET.Element, np.random.Generator, Mapping[str, Any]], None]


def _f(*values: float) -> str:
    return " ".join(f"{v:.6g}" for v in values)


def _geom(parent: ET.Element, name: str, **attributes: str) -> ET.Element:
    return ET.SubElement(parent, "geom", {"name": name, **_WORLD_GEOM, **attributes})


def _section(root: ET.Element, tag: str) -> ET.Element:
    found = root.find(tag)
    return found if found is not None else ET.SubElement(root, tag)


def _choice(params: Mapping[str, Any], key: str, allowed: tuple[str, ...]) -> str:
    value = str(params[key]).upper()
    if value not in allowed:
        raise RobotModelError(f"{key}={params[key]!r}; expected one of {', '.join(allowed)}")
    return value


def _flag(params: Mapping[str, Any], key: str) -> bool:
    # command lines hand parameters over as text, so "false" must not read as true
    value = params[key]
    if isinstance(value, bool):
        return value
    text = str(value).strip().lower()
    if text not in ("true", "false", "1", "0"):
        raise RobotModelError(f"{key}={value!r}; expected true or false")
    return text in ("true", "1")


def _positive(params: Mapping[str, Any], key: str) -> float:
    value = float(params[key])
    if not value > 0.0:
        raise RobotModelError(f"{key}={params[key]!r}; expected a positive number")
    return value


def _build_flat(root: ET.Element, rng: np.random.Generator, params: Mapping[str, Any]) -> None:
    floor = root.find("worldbody/geom[@name='floor']")
    assert floor is not None
    floor.set("friction", _f(_positive(params, "friction"), 0.02, 0.001))


def _build_door(root: ET.Element, rng: np.random.Generator, params: Mapping[str, Any]) -> None:
    hinge = _choice(params, "hinge", ("LEFT", "RIGHT"))
    opening = _choice(params, "opening", ("PUSH", "PULL"))
    width_m = _positive(params, "width_m")
    lever_height_m = _positive(params, "lever_height_m")
    friction_nm = float(params["hinge_friction_nm"])
    if friction_nm < 0.0:
        raise RobotModelError(f"hinge_friction_nm={friction_nm!r}; expected 0 or more")
    start_open_rad = math.radians(float(params["start_open_deg"]))
    if not 0.0 <= start_open_rad <= DOOR_OPEN_LIMIT_RAD:
        raise RobotModelError(
            f"start_open_deg={params['start_open_deg']!r}; expected 0 to "
            f"{math.degrees(DOOR_OPEN_LIMIT_RAD):g}"
        )
    jitter_m = float(params["pose_jitter_m"])
    jitter_rad = math.radians(float(params["yaw_jitter_deg"]))
    layout = door_layout(hinge, opening, width_m, lever_height_m)
    open_rad = math.radians(float(params["open_angle_deg"]))
    if not 0.0 <= open_rad <= DOOR_OPEN_LIMIT_RAD:
        raise RobotModelError(f"open_angle_deg={params['open_angle_deg']!r}; expected 0 to 100")
    # a door given a start angle starts there and swings toward its rest angle
    initial_rad = start_open_rad if start_open_rad > 0.0 else open_rad
    # h: the hinge side in y (robot's left is +y); o: the opening direction in x (away is +x)
    h, o = hinge_sign(hinge), opening_sign(opening)
    x_m = float(params["distance_m"]) + rng.uniform(-jitter_m, jitter_m)
    y_m = float(params["lateral_m"]) + rng.uniform(-jitter_m, jitter_m)
    yaw_rad = math.radians(float(params["yaw_deg"])) + rng.uniform(-jitter_rad, jitter_rad)

    height_m, depth_m, post_m = DOOR_HEIGHT_M, FRAME_DEPTH_M, POST_WIDTH_M
    thick_m, gap_m = PANEL_THICKNESS_M, PANEL_GAP_M
    frame = ET.SubElement(
        root.find("worldbody"),  # type: ignore[arg-type]
        "body",
        {"name": "door_frame", "pos": _f(x_m, y_m, 0.0), "euler": _f(0.0, 0.0, yaw_rad)},
    )
    rgba = {"rgba": "0.55 0.45 0.35 1"}
    for side, sy in (("left", 1.0), ("right", -1.0)):
        _geom(
            frame,
            f"door_frame_post_{side}",
            type="box",
            size=_f(depth_m / 2, post_m / 2, height_m / 2 + post_m / 2),
            pos=_f(0.0, sy * (width_m + post_m) / 2, height_m / 2 + post_m / 2),
            **rgba,
        )
    _geom(
        frame,
        "door_frame_header",
        type="box",
        size=_f(depth_m / 2, width_m / 2, post_m / 2),
        pos=_f(0.0, 0.0, height_m + post_m / 2),
        **rgba,
    )
    # The panel sits flush with the face it opens towards; the stop fills the rest of the depth
    # on the other face, so the push side shows a recess and the door cannot swing through.
    stop_depth_m = depth_m - thick_m - gap_m
    stop_x = -o * (depth_m / 2 - stop_depth_m / 2)
    lip_m = STOP_LIP_M
    for side, sy in (("left", 1.0), ("right", -1.0)):
        _geom(
            frame,
            f"door_frame_stop_{side}",
            type="box",
            size=_f(stop_depth_m / 2, lip_m / 2, height_m / 2),
            pos=_f(stop_x, sy * (width_m - lip_m) / 2, height_m / 2),
            **rgba,
        )
    _geom(
        frame,
        "door_frame_stop_header",
        type="box",
        size=_f(stop_depth_m / 2, width_m / 2, lip_m / 2),
        pos=_f(stop_x, 0.0, height_m - lip_m / 2),
        **rgba,
    )

    # The hinge axis runs along the panel's edge on its opening face, so it clears the jamb.
    # MuJoCo skips parent-child contacts, so the panel never touches its frame: the hinge's
    # lower limit is the stop, and the stop geoms are there for perception.
    panel_width_m = layout.panel_width_m
    panel = ET.SubElement(frame, "body", {"name": "door_panel", "pos": _f(*layout.hinge_in_frame)})
    ET.SubElement(
        panel,
        "joint",
        {
            "name": DOOR_HINGE_JOINT,
            "type": "hinge",
            "axis": _f(0.0, 0.0, o * h),
            "range": _f(0.0, DOOR_OPEN_LIMIT_RAD),
            "limited": "true",
            "stiffness": str(_positive(params, "closing_stiffness_nm_per_rad")),
            # an open door is held open by its spring, as by a door stop
            "springref": _f(open_rad),
            "damping": "8",
            "frictionloss": f"{friction_nm:.6g}",
            "armature": "0.1",
        },
    )
    _geom(
        panel,
        "door_panel",
        type="box",
        mass="20",
        size=_f(thick_m / 2, panel_width_m / 2, (height_m - 2 * gap_m) / 2),
        pos=_f(*layout.panel_center_in_panel),
        rgba="0.8 0.75 0.6 1",
    )

    # lever on both faces, its pivot near the free edge; its arm points to the hinge
    lever = ET.SubElement(
        panel, "body", {"name": "door_lever", "pos": _f(*layout.lever_pivot_in_panel)}
    )
    ET.SubElement(
        lever,
        "joint",
        {
            "name": DOOR_LEVER_JOINT,
            "type": "hinge",
            "axis": _f(-h, 0.0, 0.0),
            "range": _f(0.0, 1.0),
            "limited": "true",
            "stiffness": "3",
            "springref": "0",
            "damping": "0.05",
            "armature": "0.001",
        },
    )
    reach_m = thick_m / 2 + LEVER_STANDOFF_M
    metal = {"rgba": "0.75 0.75 0.8 1", "mass": "0.1"}
    _geom(
        lever,
        "door_lever_spindle",
        type="cylinder",
        size="0.008",
        fromto=_f(-reach_m, 0.0, 0.0, reach_m, 0.0, 0.0),
        **metal,
    )
    _geom(
        lever,
        "door_lever",
        type="capsule",
        size="0.012",
        fromto=_f(-reach_m, 0.0, 0.0, -reach_m, h * LEVER_LENGTH_M, 0.0),
        **metal,
    )
    _geom(
        lever,
        "door_lever_back",
        type="capsule",
        size="0.012",
        fromto=_f(reach_m, 0.0, 0.0, reach_m, h * LEVER_LENGTH_M, 0.0),
        **metal,
    )
    ET.SubElement(
        lever, "site", {"name": "door_handle", "pos": _f(*layout.handle_in_lever), "size": "0.01"}
    )

    equality = _section(root, "equality")
    ET.SubElement(
        equality,
        "joint",
        {
            "name": DOOR_LATCH_EQUALITY,
            "joint1": DOOR_HINGE_JOINT,
            "polycoef": "0 0 0 0 0",
            "active": "true" if initial_rad == 0.0 else "false",
        },
    )
    custom = _section(root, "custom")
    ET.SubElement(
        custom,
        "numeric",
        {
            "name": DOOR_LEVER_RELEASE_ANGLE_NUMERIC,
            "data": str(DOOR_LEVER_RELEASE_ANGLE_RAD),
        },
    )
    ET.SubElement(
        custom, "numeric", {"name": DOOR_INITIAL_ANGLE_NUMERIC, "data": f"{initial_rad:.9g}"}
    )


def _build_table(root: ET.Element, rng: np.random.Generator, params: Mapping[str, Any]) -> None:
    height_m = _positive(params, "height_m")
    yaw_rad = math.radians(float(params["yaw_deg"]))
    worldbody = root.find("worldbody")
    assert worldbody is not None
    x_m, y_m = float(params["distance_m"]), float(params["lateral_m"])
    table = ET.SubElement(
        worldbody,
        "body",
        {"name": "table", "pos": _f(x_m, y_m, 0.0), "euler": _f(0.0, 0.0, yaw_rad)},
    )
    half_x, half_y, top_m = 0.4, 0.6, 0.03
    wood = {"rgba": "0.6 0.4 0.25 1"}
    _geom(
        table,
        "table_top",
        type="box",
        size=_f(half_x, half_y, top_m / 2),
        pos=_f(0.0, 0.0, height_m - top_m / 2),
        **wood,
    )
    leg_h = (height_m - top_m) / 2
    for name, sx, sy in (
        ("front_left", -1, 1),
        ("front_right", -1, -1),
        ("back_left", 1, 1),
        ("back_right", 1, -1),
    ):
        _geom(
            table,
            f"table_leg_{name}",
            type="box",
            size=_f(0.025, 0.025, leg_h),
            pos=_f(sx * (half_x - 0.05), sy * (half_y - 0.05), leg_h),
            **wood,
        )
    if not _flag(params, "with_objects"):
        return
    cos, sin = math.cos(yaw_rad), math.sin(yaw_rad)

    def on_top(local_x: float, local_y: float, half_height_m: float) -> str:
        return _f(
            x_m + cos * local_x - sin * local_y,
            y_m + sin * local_x + cos * local_y,
            height_m + half_height_m + 0.001,
        )

    # objects near the robot's edge, jittered by the seed so grasps are not memorised
    cup_x, cup_y = -0.25 + rng.uniform(-0.03, 0.03), 0.15 + rng.uniform(-0.05, 0.05)
    cup_pos = on_top(cup_x, cup_y, 0.05)
    cup = ET.SubElement(
        worldbody, "body", {"name": "cup", "pos": cup_pos, "euler": _f(0.0, 0.0, yaw_rad)}
    )
    ET.SubElement(cup, "freejoint", {"name": "cup_free"})
    _geom(cup, "cup", type="cylinder", size="0.04 0.05", mass="0.3", rgba="0.9 0.2 0.2 1")
    box_x, box_y = -0.2 + rng.uniform(-0.03, 0.03), -0.2 + rng.uniform(-0.05, 0.05)
    box_pos, box_yaw = on_top(box_x, box_y, 0.04), yaw_rad + rng.uniform(-0.3, 0.3)
    box = ET.SubElement(
        worldbody, "body", {"name": "box", "pos": box_pos, "euler": _f(0.0, 0.0, box_yaw)}
    )
    ET.SubElement(box, "freejoint", {"name": "box_free"})
    _geom(box, "box", type="box", size="0.06 0.04 0.04", mass="0.5", rgba="0.2 0.4 0.9 1")


class _WorldSpec:
    def __init__(self, builder: Builder, defaults: Mapping[str, Any], doc: str) -> None:
        self.builder = builder
        self.defaults = MappingProxyType(dict(defaults))
        self.doc = doc


WORLDS: Mapping[str, _WorldSpec] = MappingProxyType(
    {
        "flat": _WorldSpec(_build_flat, {"friction": 1.0}, "open floor"),
        "door": _WorldSpec(
            _build_door,
            {
                "hinge": "LEFT",
                "opening": "PUSH",
                "distance_m": 1.5,
                "lateral_m": 0.0,
                "yaw_deg": 0.0,
                "width_m": 0.9,
                "lever_height_m": 1.0,
                "pose_jitter_m": 0.03,
                "yaw_jitter_deg": 3.0,
                "closing_stiffness_nm_per_rad": 10.0,
                "hinge_friction_nm": 0.5,
                "open_angle_deg": 0.0,
                "start_open_deg": 0.0,
            },
            "a latched, spring-closed lever door across the robot's path",
        ),
        "table": _WorldSpec(
            _build_table,
            {
                "height_m": 0.75,
                "distance_m": 0.9,
                "lateral_m": 0.0,
                "yaw_deg": 0.0,
                "with_objects": True,
            },
            "a table with a cup and a box",
        ),
    }
)


def world_parameters(name: str) -> Mapping[str, Any]:
    """The parameters of a world and their defaults."""
    if name not in WORLDS:
        raise UnknownNameError("world", name, WORLDS)
    return WORLDS[name].defaults


def build_world(
    name: str, seed: int = 0, humanoid_path: str | Path = HUMANOID_MJCF_PATH, **params: Any
) -> str:
    """The MJCF text of a world with the humanoid merged in.

    Worlds: ``flat`` (friction); ``door`` (hinge LEFT|RIGHT as seen by the robot, opening
    PUSH|PULL, the door frame at distance_m ahead, lateral_m to the left and turned yaw_deg, each
    moved further by pose_jitter_m and yaw_jitter_deg drawn from the seed; width_m,
    lever_height_m, closing_stiffness_nm_per_rad, hinge_friction_nm, open_angle_deg: the hinge
    angle it rests at (held there by its spring, as by a door stop) and starts at, unlatched when
    above 0; start_open_deg: a start angle instead, from which the spring swings it back toward
    its rest angle, where a closed door latches again); ``table`` (height_m, distance_m,
    lateral_m, yaw_deg, with_objects; object placement drawn from the seed). The door's latch
    is an equality the sim toggles, see ``robot.model.door_latch``.

    Args:
        name: the world.
        seed: seeds the random pose and placement draws.
        humanoid_path: the robot MJCF to merge.
        **params: world parameters; missing ones take their defaults.

    Returns:
        Self-contained MJCF text.

    Raises:
        UnknownNameError: unknown world or parameter.
        RobotModelError: a parameter value is invalid.
    """
    defaults = world_parameters(name)
    for key in params:
        if key not in defaults:
            raise UnknownNameError(f"parameter of world {name!r}", key, defaults)
    root = ET.parse(humanoid_path).getroot()
    root.set("model", f"{name}_world")
    asset = _section(root, "asset")
    ET.SubElement(
        asset,
        "texture",
        {
            "name": "floor_grid",
            "type": "2d",
            "builtin": "checker",
            "width": "512",
            "height": "512",
            "rgb1": "0.35 0.4 0.45",
            "rgb2": "0.25 0.3 0.35",
        },
    )
    ET.SubElement(
        asset, "material", {"name": "floor_grid", "texture": "floor_grid", "texrepeat": "10 10"}
    )
    worldbody = root.find("worldbody")
    assert worldbody is not None
    # floor and light go first so body indices of the robot do not depend on the world
    worldbody.insert(
        0,
        ET.Element(
            "light",
            {
                "name": "sun",
                "pos": "0 0 4",
                "dir": "0.2 0.1 -1",
                "directional": "true",
                "castshadow": "true",
            },
        ),
    )
    worldbody.insert(
        0,
        ET.Element(
            "geom",
            {
                "name": "floor",
                "type": "plane",
                "size": "10 10 0.1",
                "material": "floor_grid",
                **_WORLD_GEOM,
            },
        ),
    )
    WORLDS[name].builder(root, np.random.default_rng(seed), {**defaults, **params})
    ET.indent(root)
    return ET.tostring(root, encoding="unicode")
