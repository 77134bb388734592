"""Offscreen head-camera renders: color, noised depth and ground-truth class segmentation."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import mujoco
import numpy as np
import numpy.typing as npt

from lcmtypes import camera_image_t, depth_image_t, pinhole_intrinsics_t, segmentation_image_t
from robot.model.model_errors import UnknownNameError
from robot.model.segmentation_classes import SEGMENTATION_CLASSES, geom_class_table
from robot.sim.lcm_conversions import pose3d

FloatArray = npt.NDArray[np.float64]

# MuJoCo cameras look along their -z with y up; the optical frame looks along +z with y down
_CAMERA_TO_OPTICAL = np.diag([1.0, -1.0, -1.0])


@dataclass(frozen=True)
class DepthNoise:
    """Depth noise growing with distance, and dropouts.

    A valid pixel at depth z gets Gaussian noise of σ = ``sigma_base_m + sigma_quadratic_per_m *
    z²`` and is dropped (stored as 0, invalid) with probability ``dropout_probability``.

    Attributes:
        sigma_base_m: noise at zero distance [m].
        sigma_quadratic_per_m: growth of the noise with the square of the depth [1/m].
        dropout_probability: chance that a valid pixel reads invalid [-].
    """

    sigma_base_m: float = 0.001
    sigma_quadratic_per_m: float = 0.002
    dropout_probability: float = 0.01

    def __post_init__(self) -> None:
        if self.sigma_base_m < 0.0 or self.sigma_quadratic_per_m < 0.0:
            raise ValueError("depth noise sigmas must not be negative")
        if not 0.0 <= self.dropout_probability <= 1.0:
            raise ValueError(f"dropout probability {self.dropout_probability} is not in [0, 1]")


NO_DEPTH_NOISE = DepthNoise(0.0, 0.0, 0.0)


class CameraFrame(NamedTuple):
    """One capture.

    Attributes:
        color: height x width x 3 RGB, uint8.
        depth_m: height x width depth along the optical axis, 0 where invalid [m], float32.
        intrinsics: fx, fy, cx, cy [px].
        position_in_world_m: optical frame origin [m].
        orientation_in_world: optical frame (x right, y down, z forward) to world, w x y z.
        segmentation: height x width class index (``SEGMENTATION_CLASSES``) from the geom each
            pixel shows, uint8; None when the renderer does not segment.
    """

    color: npt.NDArray[np.uint8]
    depth_m: npt.NDArray[np.float32]
    intrinsics: pinhole_intrinsics_t
    position_in_world_m: FloatArray
    orientation_in_world: FloatArray
    segmentation: npt.NDArray[np.uint8] | None = None


def intrinsics_from_fovy(width_px: int, height_px: int, fovy_deg: float) -> pinhole_intrinsics_t:
    """Pinhole intrinsics of a MuJoCo camera (square pixels, centred principal point).

    The principal point is in pixel-index coordinates (pixel u covers [u - 0.5, u + 0.5]), so a
    ray through pixel (u, v) is ((u - cx) / fx, (v - cy) / fy, 1).
    """
    fy = 0.5 * height_px / math.tan(math.radians(fovy_deg) / 2.0)
    message = pinhole_intrinsics_t()
    message.fx, message.fy = fy, fy
    message.cx, message.cy = (width_px - 1) / 2.0, (height_px - 1) / 2.0
    return message


class CameraRenderer:
    """Renders one MJCF camera's color and depth offscreen (needs MUJOCO_GL=egl or osmesa).

    Color, depth and segmentation come from the same camera, so they are pixel-aligned. The
    segmentation is MuJoCo's segmentation render mapped from geom ids to classes by geom name
    (``robot.model.segmentation_classes``): ground truth, for the ``sim_segmentation`` detector
    backend and for training data.

    Args:
        model: the world model.
        camera: the MJCF camera name.
        width_px: image width [px].
        height_px: image height [px].
        min_range_m: nearer depths are invalid [m].
        max_range_m: farther depths are invalid [m].
        noise: the depth noise model; ``NO_DEPTH_NOISE`` for exact depth.
        seed: seeds the noise.
        camera_name: the name written into the messages.
        shadows: render shadows and reflections; off by default because on CPU-only Mesa they
            cost about six times the rest of a color frame.
        segmentation: also render the class segmentation.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        camera: str = "head_depth",
        width_px: int = 320,
        height_px: int = 240,
        min_range_m: float = 0.1,
        max_range_m: float = 10.0,
        noise: DepthNoise = DepthNoise(),
        seed: int = 0,
        camera_name: str = "head",
        shadows: bool = False,
        segmentation: bool = True,
    ) -> None:
        camera_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
        if camera_id < 0:
            known = [model.camera(i).name for i in range(model.ncam)]
            raise UnknownNameError("camera", camera, known)
        if width_px <= 0 or height_px <= 0:
            raise ValueError(f"image size {width_px}x{height_px} must be positive")
        if not 0.0 <= min_range_m < max_range_m:
            raise ValueError(f"depth range [{min_range_m}, {max_range_m}] m is empty")
        self.model = model
        self.camera_id = camera_id
        self.camera_name = camera_name
        self.width_px, self.height_px = width_px, height_px
        self.min_range_m, self.max_range_m = min_range_m, max_range_m
        self.noise = noise
        self.shadows = shadows
        self.segmentation = segmentation
        self._geom_classes = geom_class_table(model)
        self.intrinsics = intrinsics_from_fovy(
            width_px, height_px, float(model.cam_fovy[camera_id])
        )
        self._rng = np.random.default_rng(seed)
        # the offscreen buffer must hold the image; enlarging it here spares the MJCF a setting
        model.vis.global_.offwidth = max(int(model.vis.global_.offwidth), width_px)
        model.vis.global_.offheight = max(int(model.vis.global_.offheight), height_px)
        self._renderer = mujoco.Renderer(model, height=height_px, width=width_px)

    def close(self) -> None:
        """Frees the GL context."""
        self._renderer.close()

    def render(self, data: mujoco.MjData) -> CameraFrame:
        """Captures color and noised depth at the state in ``data``."""
        renderer = self._renderer
        renderer.disable_depth_rendering()
        renderer.update_scene(data, camera=self.camera_id)
        if not self.shadows:
            renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
            renderer.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = False
        color = renderer.render().copy()
        renderer.enable_depth_rendering()
        renderer.update_scene(data, camera=self.camera_id)
        depth = renderer.render().astype(np.float64)
        renderer.disable_depth_rendering()
        depth = self._noised(depth)
        segmentation = self._segmentation(data) if self.segmentation else None
        rotation = data.cam_xmat[self.camera_id].reshape(3, 3) @ _CAMERA_TO_OPTICAL
        quaternion = np.zeros(4)
        mujoco.mju_mat2Quat(quaternion, rotation.reshape(9))
        return CameraFrame(
            color=color,
            depth_m=depth.astype(np.float32),
            intrinsics=self.intrinsics,
            position_in_world_m=data.cam_xpos[self.camera_id].copy(),
            orientation_in_world=quaternion,
            segmentation=segmentation,
        )

    def _segmentation(self, data: mujoco.MjData) -> npt.NDArray[np.uint8]:
        renderer = self._renderer
        renderer.enable_segmentation_rendering()
        renderer.update_scene(data, camera=self.camera_id)
        ids = renderer.render()
        renderer.disable_segmentation_rendering()
        # channel 0 is the object id, channel 1 its type; -1 where nothing was hit
        is_geom = (ids[:, :, 1] == int(mujoco.mjtObj.mjOBJ_GEOM)) & (ids[:, :, 0] >= 0)
        classes = np.zeros(ids.shape[:2], dtype=np.uint8)
        classes[is_geom] = self._geom_classes[ids[:, :, 0][is_geom]]
        return classes

    def _noised(self, depth_m: FloatArray) -> FloatArray:
        valid = (depth_m >= self.min_range_m) & (depth_m <= self.max_range_m)
        noise = self.noise
        sigma_m = noise.sigma_base_m + noise.sigma_quadratic_per_m * depth_m**2
        if noise.sigma_base_m > 0.0 or noise.sigma_quadratic_per_m > 0.0:
            depth_m = depth_m + sigma_m * self._rng.standard_normal(depth_m.shape)
        if noise.dropout_probability > 0.0:
            valid &= self._rng.random(depth_m.shape) >= noise.dropout_probability
        # noise can push a pixel out of range; the message promises only in-range values
        valid &= (depth_m >= self.min_range_m) & (depth_m <= self.max_range_m)
        return np.where(valid, depth_m, 0.0)

    def messages(self, frame: CameraFrame, utime: int) -> tuple[camera_image_t, depth_image_t]:
        """The CAMERA_COLOR and CAMERA_DEPTH messages of a capture, both stamped ``utime``."""
        pose = pose3d(frame.position_in_world_m, frame.orientation_in_world)
        color = camera_image_t()
        color.utime = utime
        color.camera_name = self.camera_name
        color.width, color.height = self.width_px, self.height_px
        color.encoding = "rgb8"
        color.intrinsics = frame.intrinsics
        color.camera_pose = pose
        color.data = np.ascontiguousarray(frame.color, dtype=np.uint8).tobytes()
        color.data_size = len(color.data)
        depth = depth_image_t()
        depth.utime = utime
        depth.camera_name = self.camera_name
        depth.width, depth.height = self.width_px, self.height_px
        depth.encoding = "32FC1"
        depth.depth_scale = 1.0
        depth.min_range, depth.max_range = self.min_range_m, self.max_range_m
        depth.intrinsics = frame.intrinsics
        depth.camera_pose = pose
        depth.data = np.ascontiguousarray(frame.depth_m, dtype="<f4").tobytes()
        depth.data_size = len(depth.data)
        return color, depth

    def segmentation_message(self, frame: CameraFrame, utime: int) -> segmentation_image_t:
        """The CAMERA_SEGMENTATION message of a capture, stamped ``utime``, marked ground truth.

        Raises:
            ValueError: the capture has no segmentation.
        """
        if frame.segmentation is None:
            raise ValueError("this capture has no segmentation; build the renderer with it")
        message = segmentation_image_t()
        message.utime = utime
        message.camera_name = self.camera_name
        message.width, message.height = self.width_px, self.height_px
        message.ground_truth = True
        message.class_names = list(SEGMENTATION_CLASSES)
        message.num_classes = len(message.class_names)
        message.data = np.ascontiguousarray(frame.segmentation, dtype=np.uint8).tobytes()
        message.data_size = len(message.data)
        return message
