"""The sim_segmentation backend's noise: misses, confidence, erosion, false positives."""

from __future__ import annotations

import numpy as np
import pytest

from robot.model.segmentation_classes import SEGMENTATION_CLASSES
from robot.perception.detector import DetectorInput
from robot.perception.perception_errors import PerceptionError
from robot.perception.sim_segmentation_detector import SegmentationNoise, SimSegmentationDetector


def labels() -> DetectorInput:
    image = np.zeros((60, 80), dtype=np.uint8)
    image[10:50, 10:30] = SEGMENTATION_CLASSES.index("door_panel")
    image[20:24, 40:60] = SEGMENTATION_CLASSES.index("door_lever")
    image[5:15, 65:75] = SEGMENTATION_CLASSES.index("door_lever")
    return DetectorInput(
        np.zeros((60, 80, 3), np.uint8), np.ones((60, 80)), image, SEGMENTATION_CLASSES
    )


def test_each_connected_component_is_an_instance() -> None:
    found = SimSegmentationDetector().detect(labels())
    assert sorted(d.class_name for d in found) == ["door_lever", "door_lever", "door_panel"]
    panel = next(d for d in found if d.class_name == "door_panel")
    assert panel.mask.sum() == 40 * 20


def test_misses_follow_their_probability() -> None:
    detector = SimSegmentationDetector(SegmentationNoise(miss_probability=0.3), seed=1)
    counts = [len(detector.detect(labels())) for _ in range(300)]
    assert np.mean(counts) / 3 == pytest.approx(0.7, abs=0.05)


def test_erosion_shrinks_and_dilation_grows_the_masks() -> None:
    eroded = SimSegmentationDetector(SegmentationNoise(mask_erosion_px=1)).detect(labels())
    dilated = SimSegmentationDetector(SegmentationNoise(mask_erosion_px=-1)).detect(labels())
    panel = [next(d for d in f if d.class_name == "door_panel") for f in (eroded, dilated)]
    assert panel[0].mask.sum() == 38 * 18 and panel[1].mask.sum() == 42 * 22


def test_false_positives_appear_at_their_rate() -> None:
    detector = SimSegmentationDetector(SegmentationNoise(false_positive_probability=1.0), seed=2)
    found = detector.detect(labels())
    assert len(found) == 4


def test_confidence_jitters_about_its_mean() -> None:
    detector = SimSegmentationDetector(
        SegmentationNoise(confidence_mean=0.8, confidence_jitter=0.05)
    )
    values = [d.confidence for _ in range(100) for d in detector.detect(labels())]
    assert np.mean(values) == pytest.approx(0.8, abs=0.02) and np.std(values) > 0.02


def test_a_probability_outside_0_1_is_refused() -> None:
    with pytest.raises(PerceptionError, match="miss_probability=1.5 is not in"):
        SegmentationNoise(miss_probability=1.5)
