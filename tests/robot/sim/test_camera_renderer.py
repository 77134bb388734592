"""Tests of the head-camera renders: sizes, intrinsics, depth on the true geometry, noise."""

from __future__ import annotations

import math
from collections.abc import Iterator

import lcm
import mujoco
import numpy as np
import pytest

from lcmtypes import camera_image_t, channels, depth_image_t, segmentation_image_t
from robot.model.segmentation_classes import SEGMENTATION_CLASSES, class_of_geom
from robot.sim.camera_renderer import (
    NO_DEPTH_NOISE,
    CameraRenderer,
    DepthNoise,
    intrinsics_from_fovy,
)
from robot.sim.sim_process import SimProcess
from robot.sim.simulation import Simulation


def test_intrinsics_follow_the_vertical_field_of_view() -> None:
    intrinsics = intrinsics_from_fovy(320, 240, 75.0)
    assert intrinsics.fy == pytest.approx(120.0 / math.tan(math.radians(37.5)))
    assert intrinsics.fx == intrinsics.fy
    assert (intrinsics.cx, intrinsics.cy) == (159.5, 119.5)


@pytest.fixture(scope="module")
def door() -> Simulation:
    return Simulation("door", seed=4)


@pytest.fixture(scope="module")
def exact(door: Simulation) -> Iterator[CameraRenderer]:
    try:
        renderer = CameraRenderer(door.model, noise=NO_DEPTH_NOISE)
    except Exception as error:  # noqa: BLE001 - each GL back end fails its own way
        pytest.skip(f"no offscreen GL (MUJOCO_GL=egl or osmesa needed): {error}")
    yield renderer
    renderer.close()


def test_the_depth_of_the_centre_pixel_lands_on_the_door_panel(
    door: Simulation, exact: CameraRenderer
) -> None:
    frame = exact.render(door.data)
    assert frame.color.shape == (240, 320, 3) and frame.color.dtype == np.uint8
    assert frame.depth_m.shape == (240, 320)
    assert 0.1 <= frame.depth_m[frame.depth_m > 0].min() and frame.depth_m.max() <= 10.0
    rotation = np.zeros(9)
    mujoco.mju_quat2Mat(rotation, frame.orientation_in_world)
    # the optical z axis looks forward (+x) and its y axis down
    assert rotation.reshape(3, 3)[:, 2] == pytest.approx([1.0, 0.0, 0.0], abs=1e-6)
    assert rotation.reshape(3, 3)[:, 1] == pytest.approx([0.0, 0.0, -1.0], abs=1e-6)
    v, u = 119, 159
    ray = np.array(
        [
            (u - exact.intrinsics.cx) / exact.intrinsics.fx,
            (v - exact.intrinsics.cy) / exact.intrinsics.fy,
            1.0,
        ]
    )
    point = frame.position_in_world_m + rotation.reshape(3, 3) @ (ray * frame.depth_m[v, u])
    panel = door.model.geom("door_panel")
    panel_center = door.data.geom_xpos[panel.id]
    panel_normal = door.data.geom_xmat[panel.id].reshape(3, 3)[:, 0]
    half_thickness_m = panel.size[0]
    # on the panel's robot-side face, to a millimetre
    distance_m = abs(float(panel_normal @ (point - panel_center)))
    assert distance_m == pytest.approx(half_thickness_m, abs=1e-3)


def test_depth_noise_grows_with_distance_and_drops_pixels(
    door: Simulation, exact: CameraRenderer
) -> None:
    noise = DepthNoise(0.001, 0.002, 0.05)
    noisy = CameraRenderer(door.model, noise=noise, seed=7)
    try:
        truth = exact.render(door.data).depth_m.astype(float)
        measured = noisy.render(door.data).depth_m.astype(float)
    finally:
        noisy.close()
    valid = truth > 0
    dropped = valid & (measured == 0)
    assert dropped.sum() / valid.sum() == pytest.approx(0.05, abs=0.01)
    kept = valid & (measured > 0)
    z = truth[kept]
    normalized = (measured[kept] - z) / (0.001 + 0.002 * z**2)
    assert normalized.std() == pytest.approx(1.0, abs=0.05)


def test_the_process_publishes_aligned_images_at_the_camera_rate(
    door: Simulation, exact: CameraRenderer, standing_hold
) -> None:
    door.reset()
    lc = lcm.LCM("memq://")
    colors: list[bytes] = []
    depths: list[bytes] = []
    segmentations: list[bytes] = []
    lc.subscribe(channels.CAMERA_COLOR, lambda _c, data: colors.append(data))
    lc.subscribe(channels.CAMERA_DEPTH, lambda _c, data: depths.append(data))
    lc.subscribe(channels.CAMERA_SEGMENTATION, lambda _c, data: segmentations.append(data))
    process = SimProcess(
        lc,
        door,
        realtime=True,
        camera_rate_hz=50.0,
        renderer_factory=lambda model: CameraRenderer(model, width_px=160, height_px=120),
    )
    try:
        process.run_ticks(21)
        process.handle_pending()
    finally:
        process.close()
    assert process.camera_period_ticks == 0  # closed
    assert len(colors) == len(depths) == len(segmentations) == 3  # ticks 0, 10, 20 at 50 Hz
    color = camera_image_t.decode(colors[-1])
    depth = depth_image_t.decode(depths[-1])
    segmentation = segmentation_image_t.decode(segmentations[-1])
    assert color.utime == depth.utime == segmentation.utime == 40_000
    assert segmentation.ground_truth and segmentation.class_names == list(SEGMENTATION_CLASSES)
    assert len(segmentation.data) == 160 * 120
    assert (color.width, color.height, color.encoding) == (160, 120, "rgb8")
    assert len(color.data) == 160 * 120 * 3
    assert depth.encoding == "32FC1" and len(depth.data) == 160 * 120 * 4
    values = np.frombuffer(depth.data, dtype="<f4")
    assert np.all((values == 0) | ((values >= depth.min_range) & (values <= depth.max_range)))
    assert 0.5 < float(np.median(values[values > 0])) < 10.0


def test_geom_names_give_classes_and_the_robot_is_background() -> None:
    assert class_of_geom("door_lever_back") == "door_lever"
    assert class_of_geom("door_frame_post_left") == "door_frame"
    assert class_of_geom("table_leg_front_left") == "table"
    assert class_of_geom("door_panel") == "door_panel"
    assert class_of_geom("head_geom") == "background"
    assert class_of_geom("floor") == "background"
    assert class_of_geom("boxer") == "background"


def test_the_segmentation_labels_the_door_where_depth_lands_on_it(
    door: Simulation, exact: CameraRenderer
) -> None:
    frame = exact.render(door.data)
    assert frame.segmentation is not None and frame.segmentation.shape == (240, 320)
    labels = {SEGMENTATION_CLASSES[i] for i in np.unique(frame.segmentation)}
    assert {"background", "door_panel", "door_lever", "door_frame"} <= labels
    panel = frame.segmentation == SEGMENTATION_CLASSES.index("door_panel")
    # the panel stands 1.5 m ahead, about 1.5 m from the camera; the floor is background
    assert 1.3 < float(np.median(frame.depth_m[panel])) < 1.8
    assert frame.segmentation[-1, 0] == 0
