"""One capture in, detections and (sometimes) a world point cloud out: pure, no LCM."""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from lcmtypes import detection_list_t, detection_t, point_cloud_t, vector3d_t
from robot.perception.depth_point_cloud import depth_array, pixel_points_in_camera
from robot.perception.detector import Detector, DetectorInput
from robot.perception.instance_centroid import instance_geometry
from robot.perception.perception_config import PerceptionConfig
from robot.perception.perception_errors import BadImageError
from robot.perception.voxel_filter import voxel_downsample


class PerceptionOutput(NamedTuple):
    """What one capture gives.

    Attributes:
        detections: the DETECTIONS message.
        point_cloud: the POINT_CLOUD message, or None on images between clouds.
    """

    detections: detection_list_t
    point_cloud: point_cloud_t | None


def color_array(message: Any) -> npt.NDArray[np.uint8]:
    """The RGB pixels of a ``camera_image_t``, height x width x 3.

    Raises:
        BadImageError: an encoding other than rgb8 / bgr8, or a size that does not match.
    """
    if message.encoding not in ("rgb8", "bgr8"):
        raise BadImageError(f"unknown color encoding {message.encoding!r}; known: rgb8, bgr8")
    pixels = np.frombuffer(bytes(message.data), dtype=np.uint8)
    if pixels.size != message.width * message.height * 3:
        raise BadImageError(
            f"color image has {pixels.size} bytes for {message.width}x{message.height} rgb8"
        )
    image = pixels.reshape(message.height, message.width, 3)
    return image[:, :, ::-1].copy() if message.encoding == "bgr8" else image


def segmentation_array(message: Any) -> npt.NDArray[np.uint8]:
    """The class indices of a ``segmentation_image_t``, height x width.

    Raises:
        BadImageError: a size that does not match.
    """
    labels = np.frombuffer(bytes(message.data), dtype=np.uint8)
    if labels.size != message.width * message.height:
        raise BadImageError(
            f"segmentation has {labels.size} pixels for {message.width}x{message.height}"
        )
    return labels.reshape(message.height, message.width)


class PerceptionPipeline:
    """Runs the detector on a capture and turns its instances into detections in world.

    The camera pose is given, not read from the images: perception passes the optical frame of
    the *estimated* head pose, so estimator drift shows in detections and cloud as on a robot.

    Args:
        detector: the backend.
        config: what to report and how to build the cloud.
    """

    def __init__(self, detector: Detector, config: PerceptionConfig = PerceptionConfig()) -> None:
        self.detector = detector
        self.config = config
        self.processed = 0

    def process(
        self,
        color: Any,
        depth: Any,
        segmentation: Any | None,
        camera_in_world: pin.SE3,
    ) -> PerceptionOutput:
        """Detections (and every ``point_cloud_period``-th time a cloud) of one capture.

        Args:
            color: the ``camera_image_t``.
            depth: the ``depth_image_t`` of the same utime.
            segmentation: the ``segmentation_image_t`` of the same utime, or None.
            camera_in_world: the optical frame in world at capture.

        Raises:
            BadImageError: malformed images, or images of different sizes.
        """
        if (color.width, color.height) != (depth.width, depth.height):
            raise BadImageError(
                f"depth image is {depth.width}x{depth.height} but the color image is "
                f"{color.width}x{color.height}; they must be pixel-aligned"
            )
        color_pixels = color_array(color)
        depth_m = depth_array(depth)
        labels, label_classes = None, ()
        if segmentation is not None:
            if (segmentation.width, segmentation.height) != (color.width, color.height):
                raise BadImageError(
                    f"segmentation is {segmentation.width}x{segmentation.height} but the color "
                    f"image is {color.width}x{color.height}"
                )
            labels = segmentation_array(segmentation)
            label_classes = tuple(segmentation.class_names)
        instances = self.detector.detect(
            DetectorInput(color_pixels, depth_m, labels, label_classes)
        )
        config = self.config
        message = detection_list_t()
        message.utime = color.utime
        message.camera_name = color.camera_name
        message.image_width, message.image_height = color.width, color.height
        for instance in instances:
            if instance.confidence < config.min_confidence:
                continue
            if config.class_names and instance.class_name not in config.class_names:
                continue
            geometry = instance_geometry(instance.mask, depth_m, depth.intrinsics, camera_in_world)
            detection = detection_t()
            detection.class_name = instance.class_name
            detection.confidence = float(instance.confidence)
            detection.instance_id = len(message.detections)
            detection.model_name = self.detector.model_name
            (
                detection.x_min,
                detection.y_min,
                detection.x_max,
                detection.y_max,
            ) = geometry.box_px
            detection.has_centroid = geometry.centroid_in_world_m is not None
            detection.centroid = vector3d_t()
            if geometry.centroid_in_world_m is not None:
                x, y, z = (float(v) for v in geometry.centroid_in_world_m)
                detection.centroid.x, detection.centroid.y, detection.centroid.z = x, y, z
            detection.num_points = geometry.num_points
            message.detections.append(detection)
        message.num_detections = len(message.detections)
        cloud = None
        if self.processed % config.point_cloud_period == 0:
            cloud = self.point_cloud(depth_m, depth.intrinsics, camera_in_world, depth.utime)
        self.processed += 1
        return PerceptionOutput(message, cloud)

    def point_cloud(
        self,
        depth_m: npt.NDArray[np.float64],
        intrinsics: Any,
        camera_in_world: pin.SE3,
        utime: int,
    ) -> point_cloud_t:
        """The world-frame cloud of a depth image, voxel-downsampled."""
        _, _, points = pixel_points_in_camera(depth_m, intrinsics)
        points = points @ camera_in_world.rotation.T + camera_in_world.translation
        points = voxel_downsample(points, self.config.voxel_size_m)
        message = point_cloud_t()
        message.utime = utime
        message.frame_name = "world"
        message.num_points = len(points)
        message.x = points[:, 0].astype(np.float32).tolist()
        message.y = points[:, 1].astype(np.float32).tolist()
        message.z = points[:, 2].astype(np.float32).tolist()
        message.colors_size = 0
        message.colors_rgb = b""
        return message
