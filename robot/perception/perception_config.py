"""What perception runs: the detector model, the confidence floor, the classes, the cloud."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

from robot.perception.perception_errors import PerceptionError
from robot.perception.sim_segmentation_detector import SIM_SEGMENTATION

DEFAULT_VOXEL_SIZE_M = 0.01


@dataclass(frozen=True)
class PerceptionConfig:
    """The run-time configuration of perception (PERCEPTION_CONFIG changes it).

    Attributes:
        model_name: the detector backend.
        min_confidence: weaker detections are not reported [-].
        class_names: the classes reported; empty reports every class of the model.
        voxel_size_m: edge of the point cloud's voxels [m].
        point_cloud_period: a POINT_CLOUD every this many processed images [-].
    """

    model_name: str = SIM_SEGMENTATION
    min_confidence: float = 0.0
    class_names: tuple[str, ...] = ()
    voxel_size_m: float = DEFAULT_VOXEL_SIZE_M
    point_cloud_period: int = 3

    def __post_init__(self) -> None:
        if not 0.0 <= self.min_confidence <= 1.0:
            raise PerceptionError(f"min_confidence {self.min_confidence} is not in [0, 1]")
        if not (math.isfinite(self.voxel_size_m) and self.voxel_size_m > 0.0):
            raise PerceptionError(f"voxel_size_m {self.voxel_size_m} must be positive")
        if self.point_cloud_period < 1:
            raise PerceptionError(f"point_cloud_period {self.point_cloud_period} must be >= 1")

    def updated(self, message: Any) -> PerceptionConfig:
        """This configuration changed by a ``perception_config_t``: an empty model name and a
        voxel size <= 0 keep the current ones; the confidence and classes always replace them.
        """
        return replace(
            self,
            model_name=message.model_name or self.model_name,
            min_confidence=float(message.min_confidence),
            class_names=tuple(message.class_names),
            voxel_size_m=(
                float(message.voxel_size_m) if message.voxel_size_m > 0.0 else self.voxel_size_m
            ),
        )
