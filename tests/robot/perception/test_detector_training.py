"""Training the segmentation net: its loss, its IoU measure, and a short run end to end."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch
from torch import nn

from robot.perception import detector_training
from robot.perception.detector_training import (
    REPORT_PATH,
    WEIGHTS_PATH,
    intersection_over_union,
    segmentation_loss,
    train_detector,
)
from robot.perception.learned_segmentation_detector import LearnedSegmentationDetector
from robot.perception.segmentation_net import LEARNED_CLASSES
from robot.perception.training_renders import TrainingRender

CLASSES = len(LEARNED_CLASSES)
LEVER = LEARNED_CLASSES.index("door_lever")


def render(seed: int) -> TrainingRender:
    rng = np.random.default_rng(seed)
    labels = np.zeros((240, 320), dtype=np.uint8)
    top, left = rng.integers(20, 60), rng.integers(20, 120)
    labels[top : top + 160, left : left + 120] = LEARNED_CLASSES.index("door_panel")
    labels[top + 80 : top + 84, left + 90 : left + 110] = LEVER
    labels[200:, :] = LEARNED_CLASSES.index("table")
    labels[:200, :8] = LEARNED_CLASSES.index("door_frame")
    # the red channel carries the class, so a net can learn it and a fake net can read it
    color = np.zeros((240, 320, 3), dtype=np.uint8)
    color[:, :, 0] = labels * 50
    return TrainingRender(color, np.full((240, 320), 2.0, dtype=np.float32), labels)


def fake_renders(count: int, seed: int) -> list[TrainingRender]:
    return [render(seed + i) for i in range(count)]


class LabelReader(nn.Module):
    """Reads the class back from the red channel: a perfect net for ``render``."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        classes = torch.round(x[:, 0] * 255.0 / 50.0).long()
        return nn.functional.one_hot(classes, CLASSES).permute(0, 3, 1, 2).float()


def one_hot_logits(labels: torch.Tensor, scale: float = 20.0) -> torch.Tensor:
    return scale * nn.functional.one_hot(labels, CLASSES).permute(0, 3, 1, 2).float()


def test_a_perfect_net_has_an_iou_of_one_for_every_class() -> None:
    iou = intersection_over_union(LabelReader(), [render(0), render(1)])
    assert iou == {name: 1.0 for name in LEARNED_CLASSES}


def test_a_lever_predicted_where_there_is_none_costs_as_missing_it_does() -> None:
    labels = torch.from_numpy(render(0).labels).long()[None]
    weights = torch.ones(CLASSES)
    right = segmentation_loss([one_hot_logits(labels)], [labels], weights)
    missed = labels.clone()
    missed[labels == LEVER] = 0
    false_lever = labels.clone()
    false_lever[:, 10:14, 10:30] = LEVER
    missing = segmentation_loss([one_hot_logits(missed)], [labels], weights)
    extra = segmentation_loss([one_hot_logits(false_lever)], [labels], weights)
    assert float(right) < 0.01
    # the lever is 80 of 76 800 pixels: plain cross entropy would barely notice either
    assert float(missing) > 0.2 and float(extra) > 0.05


def test_a_short_training_run_writes_weights_the_detector_loads(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(detector_training, "training_renders", fake_renders)
    report = train_detector(5, 4, 2, steps=2, model_dir=tmp_path, log=lambda _: None)
    assert report["steps"] == 2 and report["held_out_seed"] == 1005
    assert report["calibration_seed"] == 2005 and "confidence_calibration" in report
    assert report["total_seconds"] >= report["render_seconds"] + report["train_seconds"]
    assert set(report["held_out_iou"]) == set(LEARNED_CLASSES)
    written = json.loads((tmp_path / REPORT_PATH.name).read_text())
    assert written["held_out_iou"] == report["held_out_iou"]
    detector = LearnedSegmentationDetector(tmp_path / WEIGHTS_PATH.name)
    assert detector.report["seed"] == 5


@pytest.mark.slow
def test_the_same_seed_trains_the_same_weights(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(detector_training, "training_renders", fake_renders)
    weights = []
    for run in ("a", "b"):
        train_detector(7, 4, 2, steps=3, model_dir=tmp_path / run, log=lambda _: None)
        weights.append(torch.load(tmp_path / run / WEIGHTS_PATH.name, weights_only=True))
    assert weights[0].keys() == weights[1].keys()
    assert all(torch.equal(weights[0][key], weights[1][key]) for key in weights[0])
