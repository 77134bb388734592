"""Per-class confidence calibration: an instance's score mapped to the precision seen at it.

An instance's raw score is the mean probability of its class over its pixels. The net's
probabilities are not precisions: a thin class (the lever) shares every pixel's probability with
the classes around it, so its instances score about 0.5 where they are right nine times out of
ten, while a panel scores 0.95. Persistent objects compare one confidence threshold across
classes, so each class's score is mapped, by a non-decreasing curve fitted on labelled renders
(isotonic regression), to the share of instances at that score that are right.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt

from robot.perception.instance_masks import components

# an instance is right when at least this share of its pixels truly are its class [-]
RIGHT_PIXEL_SHARE = 0.5
# the score bins of the calibration table [-]
TABLE_BINS = (0.0, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)


class InstanceOutcome(NamedTuple):
    """One predicted instance of a labelled image.

    Attributes:
        class_name: its predicted class.
        score: the mean probability of that class over its pixels [-].
        right: whether at least ``RIGHT_PIXEL_SHARE`` of its pixels are of that class.
        area_px: its pixels.
    """

    class_name: str
    score: float
    right: bool
    area_px: int


def instance_outcomes(
    probabilities: npt.NDArray[np.floating],
    labels: npt.NDArray[np.integer],
    classes: Sequence[str],
) -> list[InstanceOutcome]:
    """The instances the detector would report in each image, scored and judged by the labels.

    Args:
        probabilities: N x classes x H x W per-pixel class probabilities.
        labels: N x H x W true class indices.
        classes: class index -> name; index 0 is background.
    """
    outcomes = []
    for image, truth in zip(probabilities, labels):
        predicted = image.argmax(axis=0).astype(np.uint8)
        for name, mask in components(predicted, classes):
            index = classes.index(name)
            outcomes.append(
                InstanceOutcome(
                    name,
                    float(image[index][mask].mean()),
                    bool((truth[mask] == index).mean() >= RIGHT_PIXEL_SHARE),
                    int(mask.sum()),
                )
            )
    return outcomes


def isotonic_fit(
    scores: Sequence[float], right: Sequence[bool]
) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """Pool-adjacent-violators: the non-decreasing step fit of ``right`` against ``scores``.

    Returns:
        Knots (the mean score of each pooled block, increasing) and the share right in each.

    Raises:
        ValueError: no scores, or lengths differ.
    """
    if not scores or len(scores) != len(right):
        raise ValueError(
            f"isotonic fit needs as many outcomes as scores, at least one; got {len(scores)} "
            f"scores and {len(right)} outcomes"
        )
    values = np.asarray(scores, dtype=float)
    # equal scores start as one block, so the knots come out strictly increasing
    unique, inverse, counts = np.unique(values, return_inverse=True, return_counts=True)
    hits = np.bincount(inverse, weights=np.asarray(right, dtype=float))
    blocks: list[list[float]] = []  # [sum of scores, sum right, count]
    for score, hit, count in zip(unique, hits, counts):
        blocks.append([float(score * count), float(hit), float(count)])
        while len(blocks) > 1 and blocks[-2][1] / blocks[-2][2] >= blocks[-1][1] / blocks[-1][2]:
            last = blocks.pop()
            blocks[-1] = [a + b for a, b in zip(blocks[-1], last)]
    return (
        tuple(block[0] / block[2] for block in blocks),
        tuple(block[1] / block[2] for block in blocks),
    )


class ConfidenceCalibration:
    """Per-class curves from raw score to confidence; a class without a curve keeps its score.

    Between knots the confidence is interpolated linearly; beyond the ends it is the end value.

    Args:
        curves: class name -> (knots, confidences), knots increasing.

    Raises:
        ValueError: a curve's knots are not increasing, or its lengths differ, or a confidence
            is outside 0..1.
    """

    def __init__(self, curves: Mapping[str, tuple[Sequence[float], Sequence[float]]]) -> None:
        self.curves: dict[str, tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]] = {}
        for name, (knots, values) in curves.items():
            x, y = np.asarray(knots, dtype=float), np.asarray(values, dtype=float)
            if x.shape != y.shape or x.size == 0 or np.any(np.diff(x) <= 0.0):
                raise ValueError(
                    f"confidence curve of {name!r} needs increasing knots, one confidence each; "
                    f"got {len(x)} knots and {len(y)} confidences"
                )
            if np.any((y < 0.0) | (y > 1.0)):
                raise ValueError(f"confidence curve of {name!r} has confidences outside 0..1")
            self.curves[name] = (x, y)

    @classmethod
    def fit(cls, outcomes: Iterable[InstanceOutcome]) -> ConfidenceCalibration:
        """One isotonic curve per class seen in ``outcomes``."""
        by_class: dict[str, list[InstanceOutcome]] = {}
        for outcome in outcomes:
            by_class.setdefault(outcome.class_name, []).append(outcome)
        return cls(
            {
                name: isotonic_fit([o.score for o in found], [o.right for o in found])
                for name, found in by_class.items()
            }
        )

    def confidence(self, class_name: str, score: float) -> float:
        """The calibrated confidence of an instance of ``class_name`` with raw ``score``."""
        curve = self.curves.get(class_name)
        if curve is None:
            return score
        return float(np.interp(score, *curve))

    def to_json(self) -> dict[str, dict[str, list[float]]]:
        """Class -> {"scores": knots, "confidences": values}, rounded to 4 digits."""
        return {
            name: {
                "scores": [round(float(v), 4) for v in x],
                "confidences": [round(float(v), 4) for v in y],
            }
            for name, (x, y) in self.curves.items()
        }

    @classmethod
    def from_json(cls, record: Mapping[str, Any]) -> ConfidenceCalibration:
        """The inverse of :meth:`to_json`."""
        return cls({name: (c["scores"], c["confidences"]) for name, c in record.items()})


def calibration_table(
    outcomes: Sequence[InstanceOutcome],
    calibration: ConfidenceCalibration,
    bins: Sequence[float] = TABLE_BINS,
) -> list[dict[str, Any]]:
    """Per class and raw-score bin: instances, share right, mean raw score, mean confidence."""
    rows = []
    for name in sorted({o.class_name for o in outcomes}):
        found = [o for o in outcomes if o.class_name == name]
        for low, high in zip(bins[:-1], bins[1:]):
            inside = [o for o in found if low <= o.score < high or (high == bins[-1] == o.score)]
            if not inside:
                continue
            rows.append(
                {
                    "class": name,
                    "score_bin": [low, high],
                    "instances": len(inside),
                    "precision": round(float(np.mean([o.right for o in inside])), 3),
                    "mean_score": round(float(np.mean([o.score for o in inside])), 3),
                    "mean_confidence": round(
                        float(np.mean([calibration.confidence(name, o.score) for o in inside])),
                        3,
                    ),
                }
            )
    return rows
