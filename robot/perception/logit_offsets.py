"""Per-class logit offsets that maximize the mean object IoU on a set of labelled images.

Training weighs the rare classes up and shows the lever far more often than a camera does, so
the trained net's class boundaries can sit off for them, and IoU is unforgiving there: a lever
3 pixels wide predicted one pixel wider on each side loses almost half of it. Adding a
per-class constant to the logits moves every boundary of that class at once; the constants are
fitted on training renders, by coordinate ascent over a grid.
"""

from __future__ import annotations

import torch

# the offsets tried for each class [logit]
OFFSET_GRID = tuple(0.5 * k for k in range(-8, 9))


def confusion(logits: torch.Tensor, labels: torch.Tensor, offsets: torch.Tensor) -> torch.Tensor:
    """classes x classes pixel counts, truth by row, prediction (logits + offsets) by column."""
    classes = logits.shape[1]
    predicted = (logits + offsets.view(1, -1, 1, 1)).argmax(dim=1)
    pairs = labels.reshape(-1).long() * classes + predicted.reshape(-1)
    return torch.bincount(pairs, minlength=classes * classes).view(classes, classes)


def class_iou(counts: torch.Tensor) -> torch.Tensor:
    """Per-class IoU from a confusion matrix; NaN for a class neither true nor predicted."""
    counts = counts.double()
    intersection = counts.diagonal()
    union = counts.sum(dim=0) + counts.sum(dim=1) - intersection
    return intersection / union


def fit_logit_offsets(logits: torch.Tensor, labels: torch.Tensor, sweeps: int = 2) -> torch.Tensor:
    """Offsets for classes 1.. (class 0, background, stays at 0) maximizing the mean object IoU.

    Args:
        logits: N x classes x H x W net outputs.
        labels: N x H x W true classes.
        sweeps: passes of coordinate ascent over the object classes.

    Returns:
        The per-class offsets to add to the logits; all zero when nothing beats them.
    """
    classes = logits.shape[1]
    offsets = torch.zeros(classes)

    def score(candidate: torch.Tensor) -> float:
        return float(class_iou(confusion(logits, labels, candidate))[1:].nan_to_num(0.0).mean())

    best = score(offsets)
    for _ in range(sweeps):
        for c in range(1, classes):
            for value in OFFSET_GRID:
                candidate = offsets.clone()
                candidate[c] = value
                if (candidate_score := score(candidate)) > best:
                    best, offsets = candidate_score, candidate
    return offsets
