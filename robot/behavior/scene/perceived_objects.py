"""Perceived scene objects a SceneAction derives: door panel, door frame, approach table.

Each builder reads its sources from the tick's context (scene objects, frames, the newest point
cloud) and returns the object's frame and scene status, or raises ``NotPerceivedYet`` with the
reason, so the action keeps waiting and, at its timeout, fails saying why.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, NamedTuple

import numpy as np
import pinocchio as pin

from robot.behavior.execution_context import ExecutionContext
from robot.scene.approach_table_estimate import TableNotFound, estimate_approach_table
from robot.scene.door_frame_estimate import LatchPostNotFound, estimate_door_frame
from robot.scene.door_panel_estimate import estimate_door_panel, refine_door_panel


class NotPerceivedYet(Exception):
    """The sources of a perceived object are not there yet; the message says what is missing."""


class PerceivedObject(NamedTuple):
    """A derived object: its frame in World and its scene status (keyword names as in Python).

    Attributes:
        pose_in_world: the object's frame.
        status: scene object fields, e.g. ``hinge_side``, ``door_type``.
    """

    pose_in_world: pin.SE3
    status: Mapping[str, Any]


def _established(context: ExecutionContext, name: str, minimum_history: int) -> Any:
    scene = context.scene
    item = scene.objects.get(name) if scene is not None else None
    if item is None or not item.is_established:
        raise NotPerceivedYet(f"no established '{name}' in the behavior scene")
    if item.history_size < minimum_history:
        raise NotPerceivedYet(
            f"'{name}' has {item.history_size} detections, fewer than {minimum_history}"
        )
    return item


def _position(item: Any) -> np.ndarray:
    return np.array([item.pose["x"], item.pose["y"], item.pose["z"]], dtype=float)


def _fresh_cloud(context: ExecutionContext, since_s: float) -> np.ndarray:
    cloud = context.point_cloud
    if cloud is None:
        raise NotPerceivedYet("no point cloud from perception yet")
    if cloud.time_s < since_s:
        raise NotPerceivedYet(
            f"the newest point cloud is from {cloud.time_s:.2f} s, before the action began "
            f"({since_s:.2f} s)"
        )
    return np.asarray(cloud.points_m)


def _frame(context: ExecutionContext, name: str) -> pin.SE3:
    if not context.frames.has(name):
        raise NotPerceivedYet(f"no frame '{name}' in the frame tree")
    return context.frames.pose_in_world(name)


def door_panel(
    context: ExecutionContext, spec: Mapping[str, Any], minimum_history: int
) -> PerceivedObject:
    """The door panel from the mechanism (frameNameA) and panel (frameNameB) detections."""
    lever = _established(context, str(spec["frameNameA"]), minimum_history)
    panel = _established(context, str(spec["frameNameB"]), minimum_history)
    cloud = context.point_cloud
    # the newest cloud, even one from before the action: the door stands still, and a cloud
    # that does not hold it leaves the detections' centroids as they are
    points = cloud.points_m if cloud is not None else None
    viewpoint = _frame(context, "Camera").translation
    try:
        estimate = estimate_door_panel(_position(lever), _position(panel), viewpoint, points)
    except ValueError as error:
        raise NotPerceivedYet(str(error)) from None
    return PerceivedObject(
        estimate.pose_in_world,
        {
            "hinge_side": estimate.hinge_side,
            "history_size": min(int(lever.history_size), int(panel.history_size)),
            "confidence": min(float(lever.confidence), float(panel.confidence)),
            "last_seen_time": max(float(lever.last_seen_time), float(panel.last_seen_time)),
        },
    )


def door_frame(
    context: ExecutionContext, spec: Mapping[str, Any], since_s: float
) -> PerceivedObject:
    """The door frame of the door panel object frameNameA, searched in a fresh cloud."""
    panel_name = str(spec["frameNameA"])
    scene = context.scene
    if scene is None or panel_name not in scene.objects:
        raise NotPerceivedYet(f"no door panel '{panel_name}' in the behavior scene")
    points = _fresh_cloud(context, since_s)
    viewpoint = _frame(context, "Camera").translation
    panel = refine_door_panel(_frame(context, panel_name), viewpoint, points)
    ground_z = float(_frame(context, "MidFeetZUp").translation[2])
    try:
        estimate = estimate_door_frame(
            panel, points, viewpoint, ground_z, int(spec["pointThreshold"])
        )
    except LatchPostNotFound as error:
        raise NotPerceivedYet(str(error)) from None
    return PerceivedObject(
        estimate.pose_in_world,
        {
            "door_type": estimate.door_type,
            "hinge_side": estimate.hinge_side,
            "open_angle_in_degrees": estimate.open_angle_deg,
            "history_size": 1,
            "confidence": 1.0,
            "last_seen_time": context.now_s,
        },
    )


def approach_table(
    context: ExecutionContext, spec: Mapping[str, Any], since_s: float
) -> PerceivedObject:
    """The table edge ahead of PelvisZUp, searched in a fresh cloud up to searchLimit."""
    points = _fresh_cloud(context, since_s)
    ground_z = float(_frame(context, "MidFeetZUp").translation[2])
    try:
        estimate = estimate_approach_table(
            _frame(context, "PelvisZUp"),
            points,
            ground_z,
            int(spec["pointThreshold"]),
            float(spec["searchLimit"]),
        )
    except TableNotFound as error:
        raise NotPerceivedYet(str(error)) from None
    return PerceivedObject(
        estimate.pose_in_world,
        {"history_size": 1, "confidence": 1.0, "last_seen_time": context.now_s},
    )
