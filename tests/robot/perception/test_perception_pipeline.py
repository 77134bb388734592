"""The perception pipeline: detections with world centroids, the cloud, and bad images refused."""

from __future__ import annotations

import math
from collections.abc import Iterator

import mujoco
import numpy as np
import pytest

from lcmtypes import camera_image_t, depth_image_t, segmentation_image_t
from robot.perception.depth_point_cloud import camera_in_world
from robot.perception.perception_config import PerceptionConfig
from robot.perception.perception_errors import BadImageError
from robot.perception.perception_pipeline import PerceptionPipeline
from robot.perception.sim_segmentation_detector import SegmentationNoise, SimSegmentationDetector
from robot.sim.camera_renderer import NO_DEPTH_NOISE, CameraRenderer
from robot.sim.simulation import Simulation

Capture = tuple[camera_image_t, depth_image_t, segmentation_image_t]


@pytest.fixture(scope="module")
def door() -> Simulation:
    return Simulation("door", seed=3, pose_jitter_m=0.0, yaw_jitter_deg=0.0)


@pytest.fixture(scope="module")
def capture(door: Simulation) -> Iterator[Capture]:
    try:
        renderer = CameraRenderer(door.model, noise=NO_DEPTH_NOISE)
    except Exception as error:  # noqa: BLE001 - each GL back end fails its own way
        pytest.skip(f"no offscreen GL (MUJOCO_GL=egl or osmesa needed): {error}")
    frame = renderer.render(door.data)
    color, depth = renderer.messages(frame, 7)
    yield color, depth, renderer.segmentation_message(frame, 7)
    renderer.close()


def geom_center(sim: Simulation, name: str) -> np.ndarray:
    return sim.data.geom_xpos[mujoco.mj_name2id(sim.model, mujoco.mjtObj.mjOBJ_GEOM, name)]


def test_detections_carry_world_centroids_on_the_objects(
    door: Simulation, capture: Capture
) -> None:
    color, depth, segmentation = capture
    output = PerceptionPipeline(SimSegmentationDetector()).process(
        color, depth, segmentation, camera_in_world(depth)
    )
    found = {d.class_name: d for d in output.detections.detections}
    assert set(found) == {"door_panel", "door_lever", "door_frame"}
    assert output.detections.utime == 7 and output.detections.image_width == 320
    lever = found["door_lever"]
    assert lever.has_centroid and lever.model_name == "sim_segmentation"
    centroid = np.array([lever.centroid.x, lever.centroid.y, lever.centroid.z])
    assert np.linalg.norm(centroid - geom_center(door, "door_lever")) < 0.02
    assert 0 < lever.x_min < lever.x_max <= 320 and lever.num_points > 10
    assert 0.9 < found["door_panel"].confidence <= 1.0


def test_the_cloud_comes_every_period_downsampled_in_world(capture: Capture) -> None:
    color, depth, segmentation = capture
    pipeline = PerceptionPipeline(
        SimSegmentationDetector(), PerceptionConfig(voxel_size_m=0.05, point_cloud_period=2)
    )
    outputs = [
        pipeline.process(color, depth, segmentation, camera_in_world(depth)) for _ in range(3)
    ]
    assert [o.point_cloud is not None for o in outputs] == [True, False, True]
    cloud = outputs[0].point_cloud
    assert cloud is not None and cloud.frame_name == "world"
    assert 500 < cloud.num_points < 320 * 240 / 5
    assert min(cloud.z) > -0.05  # nothing below the floor


def test_the_camera_pose_given_moves_everything(capture: Capture) -> None:
    color, depth, segmentation = capture
    camera = camera_in_world(depth)
    shifted = camera.copy()
    shifted.translation = camera.translation + np.array([0.0, 0.1, 0.0])
    pipeline = PerceptionPipeline(SimSegmentationDetector())
    a = pipeline.process(color, depth, segmentation, camera).detections.detections[0]
    b = pipeline.process(color, depth, segmentation, shifted).detections.detections[0]
    assert b.centroid.y - a.centroid.y == pytest.approx(0.1)


def test_classes_and_confidence_filter_what_is_reported(capture: Capture) -> None:
    color, depth, segmentation = capture
    config = PerceptionConfig(min_confidence=0.5, class_names=("door_lever",))
    detector = SimSegmentationDetector(SegmentationNoise(confidence_mean=0.6))
    output = PerceptionPipeline(detector, config).process(
        color, depth, segmentation, camera_in_world(depth)
    )
    assert [d.class_name for d in output.detections.detections] == ["door_lever"]


def test_a_depth_image_of_another_size_is_refused(capture: Capture) -> None:
    color, depth, segmentation = capture
    small = depth_image_t.decode(depth.encode())
    small.width, small.height = 160, 120
    with pytest.raises(
        BadImageError, match="depth image is 160x120 but the color image is 320x240"
    ):
        PerceptionPipeline(SimSegmentationDetector()).process(
            color, small, segmentation, camera_in_world(depth)
        )


def test_nan_depth_is_refused(capture: Capture) -> None:
    color, depth, segmentation = capture
    bad = depth_image_t.decode(depth.encode())
    values = np.frombuffer(bad.data, dtype="<f4").copy()
    values[100:110] = math.nan
    bad.data = values.tobytes()
    with pytest.raises(BadImageError, match="10 NaN pixels"):
        PerceptionPipeline(SimSegmentationDetector()).process(
            color, bad, segmentation, camera_in_world(depth)
        )


def test_sim_segmentation_without_its_render_says_what_is_missing(capture: Capture) -> None:
    color, depth, _ = capture
    with pytest.raises(BadImageError, match="CAMERA_SEGMENTATION"):
        PerceptionPipeline(SimSegmentationDetector()).process(
            color, depth, None, camera_in_world(depth)
        )
