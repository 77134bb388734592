"""The point cloud from the simulated depth camera lands on the true geometry."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from lcmtypes import depth_image_t
from robot.perception.depth_point_cloud import depth_array, points_in_world
from robot.sim.camera_renderer import NO_DEPTH_NOISE, CameraRenderer
from robot.sim.simulation import Simulation


def geom_frame(sim: Simulation, name: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    geom = mujoco.mj_name2id(sim.model, mujoco.mjtObj.mjOBJ_GEOM, name)
    return (
        sim.data.geom_xpos[geom].copy(),
        sim.data.geom_xmat[geom].reshape(3, 3).copy(),
        sim.model.geom_size[geom].copy(),
    )


@pytest.fixture(scope="module")
def door_cloud() -> tuple[Simulation, np.ndarray, np.ndarray]:
    sim = Simulation("door", pose_jitter_m=0.0, yaw_jitter_deg=0.0, distance_m=2.0)
    try:
        renderer = CameraRenderer(sim.model, noise=NO_DEPTH_NOISE)
        frame = renderer.render(sim.data)
    except Exception as error:  # no offscreen GL here
        pytest.skip(f"no offscreen GL (MUJOCO_GL=egl or osmesa needed): {error}")
    _, depth = renderer.messages(frame, 0)
    return sim, points_in_world(depth), np.asarray(frame.position_in_world_m)


def test_points_on_the_door_panel_lie_on_its_face_within_a_centimetre(door_cloud) -> None:
    sim, points, camera_m = door_cloud
    center, rotation, size = geom_frame(sim, "door_panel")
    lever_m = geom_frame(sim, "door_lever")[0]
    local = (points - center) @ rotation
    thin = int(np.argmin(size))
    wide = [axis for axis in range(3) if axis != thin]
    on_panel = (
        np.all(np.abs(local[:, wide]) <= size[wide] - 0.02, axis=1)
        & (np.abs(local[:, thin]) < 0.2)
        & (np.linalg.norm(points - lever_m, axis=1) > 0.2)
    )
    assert on_panel.sum() > 1000
    distance_m = np.linalg.norm(points[on_panel] - camera_m, axis=1)
    assert 1.8 < np.median(distance_m) < 2.6  # the panel is about 2 m away
    offset_m = np.abs(np.abs(local[on_panel, thin]) - size[thin])
    assert offset_m.max() < 0.01


def test_floor_points_lie_on_the_floor(door_cloud) -> None:
    _, points, camera_m = door_cloud
    low = points[points[:, 2] < 0.1]
    assert len(low) > 100 and np.abs(low[:, 2]).max() < 0.01


def test_a_depth_image_of_another_encoding_is_refused() -> None:
    message = depth_image_t()
    message.encoding, message.width, message.height = "mono8", 1, 1
    with pytest.raises(ValueError, match="unknown depth encoding 'mono8'"):
        depth_array(message)
