"""Logit offsets: a net whose lever boundary sits too far out gets it pulled back in."""

from __future__ import annotations

import torch

from robot.perception.logit_offsets import class_iou, confusion, fit_logit_offsets


def test_the_confusion_counts_each_pixel_once_and_gives_per_class_iou() -> None:
    labels = torch.tensor([[[0, 1, 1, 2]]])
    logits = torch.nn.functional.one_hot(torch.tensor([[[0, 1, 2, 2]]]), 3).permute(0, 3, 1, 2)
    counts = confusion(logits.float(), labels, torch.zeros(3))
    assert int(counts.sum()) == 4 and counts.tolist() == [[1, 0, 0], [0, 1, 1], [0, 0, 1]]
    assert class_iou(counts).tolist() == [1.0, 0.5, 0.5]


def test_an_overgrown_class_is_shrunk_back_to_its_true_extent() -> None:
    # class 1 is a bar 2 pixels wide; the logits favour it over background out to 4 pixels
    labels = torch.zeros(1, 20, 20, dtype=torch.long)
    labels[0, :, 9:11] = 1
    distance = (torch.arange(20).float() - 9.5).abs().expand(20, 20)
    logits = torch.stack([distance - 3.0, torch.zeros(20, 20)])[None]
    before = class_iou(confusion(logits, labels, torch.zeros(2)))[1]
    offsets = fit_logit_offsets(logits, labels)
    after = class_iou(confusion(logits, labels, offsets))[1]
    assert float(before) < 0.5 and float(after) == 1.0 and float(offsets[0]) == 0.0


def test_offsets_stay_zero_when_the_net_is_already_right() -> None:
    labels = torch.zeros(1, 8, 8, dtype=torch.long)
    labels[0, 2:5, 2:5] = 1
    logits = 4.0 * torch.nn.functional.one_hot(labels, 2).permute(0, 3, 1, 2).float()
    assert fit_logit_offsets(logits, labels).tolist() == [0.0, 0.0]
