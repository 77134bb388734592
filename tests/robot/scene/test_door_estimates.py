"""Door panel and door frame from what the camera sees, judged by the simulator's door."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

from robot.scenario.door_perception_metrics import DoorTruth, door_metrics
from robot.scene.door_frame_estimate import LatchPostNotFound, estimate_door_frame
from robot.scene.door_panel_estimate import estimate_door_panel
from tests.robot.scene.conftest import View


@pytest.mark.parametrize(
    ("hinge", "opening", "angle_deg", "distance_m"),
    [
        ("LEFT", "PUSH", 0.0, 1.6),
        ("RIGHT", "PULL", 0.0, 1.6),
        ("RIGHT", "PUSH", 18.0, 1.6),
        # a pull door ajar toward the robot hides its latch post from closer up
        ("LEFT", "PULL", 18.0, 1.9),
        ("LEFT", "PUSH", 60.0, 1.6),
        # swung toward the robot: the far face's handle shows past the free edge
        ("RIGHT", "PULL", 50.0, 1.6),
        ("RIGHT", "PUSH", 85.0, 1.6),
    ],
)
def test_the_door_frame_is_found_within_the_done_bounds(
    door_view: Callable[..., View], hinge: str, opening: str, angle_deg: float, distance_m: float
) -> None:
    view = door_view(
        2,
        hinge=hinge,
        opening=opening,
        open_angle_deg=angle_deg,
        distance_m=distance_m,
        pose_jitter_m=0.1,
        yaw_jitter_deg=8.0,
    )
    lever = view.centroids["door_lever"]
    panel = estimate_door_panel(lever, view.centroids["door_panel"], view.camera_m, view.points_m)
    assert panel.hinge_side == hinge
    # the library's door frame threshold (door/DoorTraversal.json, "Set up door frame")
    frame = estimate_door_frame(panel, view.points_m, view.camera_m, 0.0, 60)
    metrics = door_metrics(
        DoorTruth(view.sim),
        view.camera_m,
        frame.door_type,
        frame.hinge_side,
        frame.open_angle_deg,
        frame.pose_in_world,
        # the door panel's origin is the lever as perceived (the scenario judges it so)
        panel.pose_in_world.translation,
    )
    assert frame.door_type == f"{hinge}_{opening}"
    assert metrics["open_angle_error_deg"] < 5.0
    assert metrics["door_frame_position_error_m"] < 0.03
    assert metrics["door_frame_yaw_error_deg"] < 3.0
    assert metrics["lever_position_error_m"] < 0.02


def test_the_panel_frame_is_at_the_lever_and_points_at_the_hinge(
    door_view: Callable[..., View],
) -> None:
    view = door_view(1, hinge="LEFT", pose_jitter_m=0.0, yaw_jitter_deg=0.0)
    lever = view.centroids["door_lever"]
    panel = estimate_door_panel(lever, view.centroids["door_panel"], view.camera_m, view.points_m)
    x_axis = panel.pose_in_world.rotation[:, 0]
    # a left-hinged door across the robot's path: from the lever, the hinge is toward +y
    assert x_axis[1] > 0.999
    assert panel.away_normal[0] > 0.999
    assert panel.face_offset_m is not None and 0.03 < panel.face_offset_m < 0.09


def test_no_post_no_header_and_no_hinge_post_in_the_cloud_is_said(
    door_view: Callable[..., View],
) -> None:
    view = door_view(1)
    lever = view.centroids["door_lever"]
    panel = estimate_door_panel(lever, view.centroids["door_panel"], view.camera_m, view.points_m)
    far_away = view.points_m + [0.0, 0.0, 10.0]
    with pytest.raises(LatchPostNotFound, match="no latch post.*neither the door header nor"):
        estimate_door_frame(panel, far_away, view.camera_m, 0.0, 60)


def test_a_latch_post_hidden_by_the_door_gives_way_to_the_hinge_side_post(
    door_view: Callable[..., View],
) -> None:
    # a pull door ajar toward the robot hides its latch post from here, and the header is out
    # of view: the hinge-side post's face gives the doorway's line
    view = door_view(
        2,
        hinge="LEFT",
        opening="PULL",
        open_angle_deg=18.0,
        distance_m=1.6,
        pose_jitter_m=0.1,
        yaw_jitter_deg=8.0,
    )
    lever = view.centroids["door_lever"]
    panel = estimate_door_panel(lever, view.centroids["door_panel"], view.camera_m, view.points_m)
    frame = estimate_door_frame(panel, view.points_m, view.camera_m, 0.0, 60)
    assert frame.post_points < 60
    metrics = door_metrics(
        DoorTruth(view.sim),
        view.camera_m,
        frame.door_type,
        frame.hinge_side,
        frame.open_angle_deg,
        frame.pose_in_world,
        lever,
    )
    assert frame.door_type == "LEFT_PULL"
    assert metrics["open_angle_error_deg"] < 5.0
    assert metrics["door_frame_position_error_m"] < 0.03
    assert metrics["door_frame_yaw_error_deg"] < 3.0


@pytest.mark.parametrize(
    ("hinge", "opening"), [("LEFT", "PUSH"), ("RIGHT", "PUSH"), ("LEFT", "PULL"), ("RIGHT", "PULL")]
)
def test_the_panel_frame_sits_on_the_handle_axis_not_on_its_visible_surface(
    door_view: Callable[..., View], hinge: str, opening: str
) -> None:
    # from where the door traversal sets the panel up (1.6 m): the handle's near surface is
    # 9 mm in front of its axis, which is where the door branches turn it about
    view = door_view(1, hinge=hinge, opening=opening, distance_m=1.6, lateral_m=0.1)
    lever = view.centroids["door_lever"]
    panel = estimate_door_panel(lever, view.centroids["door_panel"], view.camera_m, view.points_m)
    handle_m = DoorTruth(view.sim).lever_seen_from(view.camera_m)
    assert np.linalg.norm(panel.pose_in_world.translation - handle_m) < 0.005
