"""Fixtures of the scene tests: what the head camera perceives of a door world or a table."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import NamedTuple

import mujoco
import numpy as np
import pytest

from robot.perception.depth_point_cloud import camera_in_world
from robot.perception.perception_pipeline import PerceptionPipeline
from robot.perception.sim_segmentation_detector import SimSegmentationDetector
from robot.sim.camera_renderer import CameraRenderer
from robot.sim.simulation import Simulation


class View(NamedTuple):
    sim: Simulation
    camera_m: np.ndarray
    points_m: np.ndarray
    centroids: dict[str, np.ndarray]


def perceive(world: str, seed: int, neck_pitch_deg: float = 15.0, **params: object) -> View:
    sim = Simulation(world, seed, **params)
    adr = sim.model.jnt_qposadr[sim.model.joint("neck_pitch").id]
    sim.data.qpos[adr] = math.radians(neck_pitch_deg)
    mujoco.mj_forward(sim.model, sim.data)
    try:
        renderer = CameraRenderer(sim.model, seed=seed)
    except Exception as error:  # noqa: BLE001 - each GL back end fails its own way
        pytest.skip(f"no offscreen GL (MUJOCO_GL=egl or osmesa needed): {error}")
    frame = renderer.render(sim.data)
    color, depth = renderer.messages(frame, 0)
    segmentation = renderer.segmentation_message(frame, 0)
    renderer.close()
    camera = camera_in_world(depth)
    output = PerceptionPipeline(SimSegmentationDetector(seed=seed)).process(
        color, depth, segmentation, camera
    )
    assert output.point_cloud is not None
    centroids: dict[str, np.ndarray] = {}
    for detection in sorted(output.detections.detections, key=lambda d: d.num_points):
        c = detection.centroid
        centroids[detection.class_name] = np.array([c.x, c.y, c.z])
    cloud = output.point_cloud
    points = np.stack([cloud.x, cloud.y, cloud.z], axis=1).astype(float)
    return View(sim, camera.translation.copy(), points, centroids)


@pytest.fixture
def door_view() -> Callable[..., View]:
    return lambda seed=1, **params: perceive("door", seed, **params)
