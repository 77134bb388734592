"""The learned backend: the net's shapes, the shipped weights and their IoU, missing weights."""

from __future__ import annotations

import json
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
from robot.perception.training_renders import LABEL_MAP
from robot.scene.persistent_detection import DetectionSettings
from robot.sim.camera_renderer import CameraRenderer
from robot.sim.simulation import Simulation


def test_the_net_gives_class_logits_at_full_resolution() -> None:
    logits = SegmentationNet()(torch.zeros(2, 4, 240, 320))
    assert logits.shape == (2, len(LEARNED_CLASSES), 240, 320)


def test_the_features_the_head_reads_are_not_rectified_so_no_class_is_capped() -> None:
    # with rectified features a class the head encodes as "every channel off" (the lever was)
    # can never be more than its bias makes it
    net = SegmentationNet().eval()
    with torch.inference_mode():
        features = net.up0(torch.randn(1, 20, 32, 32))
    assert float(features.min()) < 0.0 < float(features.max())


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


@pytest.mark.skipif(not WEIGHTS_PATH.is_file(), reason="no trained weights shipped")
def test_the_shipped_weights_meet_the_iou_target_and_find_the_lever_confidently() -> None:
    report = json.loads(REPORT_PATH.read_text())
    assert report["mean_object_iou"] >= 0.8 and report["held_out_iou"]["door_lever"] > 0.5
    sim = Simulation("door", 3)
    renderer = CameraRenderer(sim.model)
    try:
        frame = renderer.render(sim.data)
    finally:
        renderer.close()
    assert frame.segmentation is not None
    truth = LABEL_MAP[frame.segmentation] == LEARNED_CLASSES.index("door_lever")
    found = make_detector(LEARNED_MODEL_NAME).detect(DetectorInput(frame.color, frame.depth_m))
    levers = [d for d in found if d.class_name == "door_lever"]
    assert truth.any() and levers
    iou, confidence = max(
        (float((d.mask & truth).sum() / (d.mask | truth).sum()), d.confidence) for d in levers
    )
    # the lever found is confident enough to become a persistent object
    assert iou > 0.4 and confidence >= DetectionSettings().stable_confidence


@pytest.mark.skipif(not WEIGHTS_PATH.is_file(), reason="no trained weights shipped")
def test_the_shipped_confidences_track_precision_on_the_held_out_renders() -> None:
    report = json.loads(REPORT_PATH.read_text())
    assert set(report["confidence_calibration"]) <= set(LEARNED_CLASSES[1:])
    rows = report["held_out_confidence_table"]
    assert {row["class"] for row in rows} >= {"door_panel", "door_lever", "door_frame"}
    # curves fitted on other renders hold on these: in each bin of 30 or more instances the
    # share right is within three standard deviations (of a binomial at the confidence) of
    # the mean confidence, plus 0.05 for the curve's own fitting error
    for row in rows:
        if row["instances"] >= 30:
            confidence = row["mean_confidence"]
            sigma = np.sqrt(confidence * (1.0 - confidence) / row["instances"])
            assert abs(row["precision"] - confidence) <= 3.0 * sigma + 0.05, row
