"""An instance's centroid: background seen through a mask's edge is left out, the object kept."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pinocchio as pin
import pytest

from robot.perception.instance_centroid import instance_geometry

INTRINSICS = SimpleNamespace(fx=200.0, fy=200.0, cx=160.0, cy=120.0)


def mask_and_depth(depths_m: list[float]) -> tuple[np.ndarray, np.ndarray]:
    """One row of pixels from column 100 on, at the given depths."""
    mask = np.zeros((240, 320), dtype=bool)
    depth = np.zeros((240, 320))
    mask[50, 100 : 100 + len(depths_m)] = True
    depth[50, 100 : 100 + len(depths_m)] = depths_m
    return mask, depth


def test_a_small_lever_with_a_third_of_its_mask_on_a_far_wall_keeps_the_lever_depth() -> None:
    # a lever seen nearly end-on, as a learned mask finds it: 9 lever pixels, 3 on the wall
    lever = [2.26, 2.30, 2.36, 2.34, 2.35, 2.37, 2.26, 2.30, 2.36]
    mask, depth = mask_and_depth(lever + [6.39, 6.49, 6.63])
    geometry = instance_geometry(mask, depth, INTRINSICS, pin.SE3.Identity())
    assert geometry.num_points == 9
    assert geometry.centroid_in_world_m is not None
    assert geometry.centroid_in_world_m[2] == pytest.approx(np.mean(lever))


def test_a_panel_seen_at_a_slant_keeps_all_its_depths() -> None:
    mask, depth = mask_and_depth(list(np.linspace(1.5, 3.0, 60)))
    geometry = instance_geometry(mask, depth, INTRINSICS, pin.SE3.Identity())
    assert geometry.num_points == 60


def test_an_object_at_one_depth_keeps_its_points_and_its_noise() -> None:
    mask, depth = mask_and_depth([2.0] * 20 + [2.01, 1.99])
    geometry = instance_geometry(mask, depth, INTRINSICS, pin.SE3.Identity())
    assert geometry.num_points == 22


def test_a_mask_without_valid_depth_has_no_centroid() -> None:
    mask, depth = mask_and_depth([0.0, float("nan")])
    geometry = instance_geometry(mask, depth, INTRINSICS, pin.SE3.Identity())
    assert geometry.centroid_in_world_m is None and geometry.num_points == 0
    assert geometry.box_px == (100.0, 50.0, 102.0, 51.0)
