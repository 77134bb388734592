"""Detector backends by model name, built on demand."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from types import MappingProxyType

from robot.model.model_errors import UnknownNameError
from robot.perception.detector import Detector
from robot.perception.sim_segmentation_detector import (
    SIM_SEGMENTATION,
    SegmentationNoise,
    SimSegmentationDetector,
)

DetectorFactory = Callable[[SegmentationNoise, int], Detector]


LEARNED_MODEL_NAME = "door_segmentation_net"


def _learned(noise: SegmentationNoise, seed: int) -> Detector:
    # torch is imported only when the learned model is asked for
    from robot.perception.learned_segmentation_detector import LearnedSegmentationDetector

    return LearnedSegmentationDetector()


DETECTORS: Mapping[str, DetectorFactory] = MappingProxyType(
    {
        SIM_SEGMENTATION: lambda noise, seed: SimSegmentationDetector(noise, seed),
        LEARNED_MODEL_NAME: _learned,
    }
)
"""Model name -> factory (noise of the sim backend, seed)."""


def make_detector(
    model_name: str, noise: SegmentationNoise = SegmentationNoise(), seed: int = 0
) -> Detector:
    """The detector of a model name.

    Raises:
        UnknownNameError: no backend has that name (the message lists them).
        DetectorError: the backend cannot be built (e.g. missing weights).
    """
    factory = DETECTORS.get(model_name)
    if factory is None:
        raise UnknownNameError("detection model", model_name, DETECTORS)
    return factory(noise, seed)
