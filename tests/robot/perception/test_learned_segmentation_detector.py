"""The learned backend: the net's shapes, the shipped weights, and missing weights refused."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch

from robot.perception.detector import DetectorInput
from robot.perception.detector_registry import LEARNED_MODEL_NAME, make_detector
from robot.perception.detector_training import REPORT_PATH, WEIGHTS_PATH
from robot.perception.learned_segmentation_detector import LearnedSegmentationDetector
from robot.perception.perception_errors import DetectorError
from robot.perception.segmentation_net import LEARNED_CLASSES, SegmentationNet


def test_the_net_gives_class_logits_at_half_resolution() -> None:
    logits = SegmentationNet()(torch.zeros(2, 4, 240, 320))
    assert logits.shape == (2, len(LEARNED_CLASSES), 120, 160)


def test_missing_weights_say_how_to_make_them(tmp_path: Path) -> None:
    with pytest.raises(DetectorError, match="run bin/train-detector"):
        LearnedSegmentationDetector(tmp_path / "none.pt")


@pytest.mark.skipif(not WEIGHTS_PATH.is_file(), reason="no trained weights shipped")
def test_the_shipped_weights_load_by_model_name_and_report_their_training() -> None:
    detector = make_detector(LEARNED_MODEL_NAME)
    assert detector.model_name == LEARNED_MODEL_NAME
    assert REPORT_PATH.is_file()
    report = detector.report  # type: ignore[attr-defined]
    assert report["seed"] >= 0 and set(report["held_out_iou"]) == set(LEARNED_CLASSES)
    rng = np.random.default_rng(0)
    inputs = DetectorInput(
        rng.integers(0, 255, (240, 320, 3), dtype=np.uint8), rng.uniform(0.5, 4.0, (240, 320))
    )
    for instance in detector.detect(inputs):
        assert instance.class_name in LEARNED_CLASSES[1:]
        assert 0.0 <= instance.confidence <= 1.0 and instance.mask.shape == (240, 320)
