"""The ``sim_segmentation`` backend: the simulator's ground-truth classes, with noise."""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from robot.model.segmentation_classes import SEGMENTATION_CLASSES
from robot.perception.detector import Detector, DetectorInput, InstanceMask
from robot.perception.instance_masks import components
from robot.perception.perception_errors import BadImageError, PerceptionError

SIM_SEGMENTATION = "sim_segmentation"


@dataclass(frozen=True)
class SegmentationNoise:
    """How far the ground-truth masks are spoiled before they are reported.

    Attributes:
        miss_probability: chance that an instance is not reported in a frame [-].
        confidence_mean: mean reported confidence [-].
        confidence_jitter: standard deviation of the confidence, clipped to 0..1 [-].
        mask_erosion_px: pixels eroded from (positive) or dilated onto (negative) each mask [px].
        false_positive_probability: chance per frame of one made-up instance of a random class,
            a random box-shaped patch of the image [-].
    """

    miss_probability: float = 0.0
    confidence_mean: float = 0.95
    confidence_jitter: float = 0.02
    mask_erosion_px: int = 0
    false_positive_probability: float = 0.0

    def __post_init__(self) -> None:
        for name in ("miss_probability", "confidence_mean", "false_positive_probability"):
            value = getattr(self, name)
            if not 0.0 <= value <= 1.0:
                raise PerceptionError(f"segmentation noise {name}={value} is not in [0, 1]")
        if self.confidence_jitter < 0.0:
            raise PerceptionError(
                f"segmentation noise confidence_jitter={self.confidence_jitter} is negative"
            )


class SimSegmentationDetector(Detector):
    """Instances from the simulator's segmentation render (one connected component each).

    A development backend, not a shortcut: it reports through the same ``InstanceMask`` as the
    learned model, and its noise (misses, confidence jitter, mask erosion or dilation, false
    positives) exercises what the behavior scene does with an imperfect detector.

    Args:
        noise: the noise model.
        seed: seeds the noise.
    """

    model_name = SIM_SEGMENTATION
    classes = SEGMENTATION_CLASSES[1:]

    def __init__(self, noise: SegmentationNoise = SegmentationNoise(), seed: int = 0) -> None:
        self.noise = noise
        self._rng = np.random.default_rng(seed)

    def detect(self, inputs: DetectorInput) -> list[InstanceMask]:
        if inputs.segmentation is None:
            raise BadImageError(
                "the sim_segmentation detector needs the simulator's CAMERA_SEGMENTATION image "
                "of the same utime; none arrived (is bin/sim run with --no-segmentation?)"
            )
        noise, rng = self.noise, self._rng
        found: list[InstanceMask] = []
        for class_name, mask in components(inputs.segmentation, inputs.segmentation_classes):
            if rng.random() < noise.miss_probability:
                continue
            mask = _morphed(mask, noise.mask_erosion_px)
            if not mask.any():
                continue
            found.append(InstanceMask(class_name, self._confidence(), mask))
        if rng.random() < noise.false_positive_probability:
            found.append(self._false_positive(inputs.segmentation.shape))
        return found

    def _confidence(self) -> float:
        noise = self.noise
        value = noise.confidence_mean + noise.confidence_jitter * self._rng.standard_normal()
        return float(np.clip(value, 0.0, 1.0))

    def _false_positive(self, shape: tuple[int, ...]) -> InstanceMask:
        rng = self._rng
        height, width = shape[:2]
        box_h = int(rng.integers(4, max(5, height // 6)))
        box_w = int(rng.integers(4, max(5, width // 6)))
        top = int(rng.integers(0, height - box_h))
        left = int(rng.integers(0, width - box_w))
        mask = np.zeros((height, width), dtype=bool)
        mask[top : top + box_h, left : left + box_w] = True
        class_name = str(self.classes[int(rng.integers(len(self.classes)))])
        return InstanceMask(class_name, self._confidence(), mask)


def _morphed(mask: np.ndarray, erosion_px: int) -> np.ndarray:
    if erosion_px == 0:
        return mask
    size = 2 * abs(erosion_px) + 1
    kernel = np.ones((size, size), dtype=np.uint8)
    binary = mask.astype(np.uint8)
    out = cv2.erode(binary, kernel) if erosion_px > 0 else cv2.dilate(binary, kernel)
    return out.astype(bool)
