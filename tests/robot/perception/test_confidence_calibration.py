"""Confidence calibration: the isotonic fit, the curves, judging instances, the table."""

from __future__ import annotations

import numpy as np
import pytest

from robot.perception.confidence_calibration import (
    ConfidenceCalibration,
    InstanceOutcome,
    calibration_table,
    instance_outcomes,
    isotonic_fit,
)

CLASSES = ("background", "door_panel", "door_lever")


def test_the_isotonic_fit_pools_the_scores_that_would_make_it_decrease() -> None:
    knots, shares = isotonic_fit([0.1, 0.2, 0.3, 0.4], [False, True, False, True])
    assert knots == pytest.approx((0.1, 0.25, 0.4)) and shares == (0.0, 0.5, 1.0)


def test_equal_scores_give_one_knot() -> None:
    knots, shares = isotonic_fit([0.5, 0.5, 0.5, 0.7], [True, False, True, True])
    assert knots == (0.5, 0.7) and shares == pytest.approx((2 / 3, 1.0))


def test_the_fit_never_decreases_and_tracks_the_share_right() -> None:
    rng = np.random.default_rng(3)
    scores = rng.uniform(0.3, 0.6, 2000)
    # right with a probability rising from 0.2 at 0.3 to 0.95 at 0.6
    right = rng.uniform(size=2000) < 0.2 + 2.5 * (scores - 0.3)
    knots, shares = isotonic_fit(list(scores), list(right))
    assert np.all(np.diff(knots) > 0) and np.all(np.diff(shares) >= 0)
    curve = ConfidenceCalibration({"door_lever": (knots, shares)})
    assert curve.confidence("door_lever", 0.45) == pytest.approx(0.575, abs=0.08)


def test_no_outcomes_is_refused() -> None:
    with pytest.raises(ValueError, match="at least one"):
        isotonic_fit([], [])


def test_a_score_maps_through_its_class_curve_and_other_classes_keep_theirs() -> None:
    calibration = ConfidenceCalibration({"door_lever": ((0.4, 0.5), (0.2, 0.9))})
    assert calibration.confidence("door_lever", 0.45) == pytest.approx(0.55)
    assert calibration.confidence("door_lever", 0.1) == 0.2
    assert calibration.confidence("door_lever", 0.7) == 0.9
    assert calibration.confidence("table", 0.33) == 0.33


def test_the_curves_round_trip_through_json() -> None:
    calibration = ConfidenceCalibration({"door_lever": ((0.4, 0.5), (0.2, 0.9))})
    again = ConfidenceCalibration.from_json(calibration.to_json())
    assert again.confidence("door_lever", 0.47) == calibration.confidence("door_lever", 0.47)


@pytest.mark.parametrize(
    ("knots", "values", "message"),
    [
        ((0.5, 0.4), (0.1, 0.2), "increasing"),
        ((0.4,), (0.1, 0.2), "increasing"),
        ((0.4, 0.5), (0.1, 1.2), "outside 0..1"),
    ],
)
def test_a_malformed_curve_is_refused(knots: tuple, values: tuple, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        ConfidenceCalibration({"door_lever": (knots, values)})


def test_instances_are_scored_by_their_class_probability_and_judged_by_their_pixels() -> None:
    labels = np.zeros((1, 20, 20), dtype=np.uint8)
    labels[0, 2:8, 2:8] = 1
    probabilities = np.zeros((1, 3, 20, 20))
    probabilities[0, 0] = 1.0
    # a panel predicted right, with probability 0.8
    probabilities[0, :, 2:8, 2:8] = np.array([0.1, 0.8, 0.1])[:, None, None]
    # a lever predicted on background, with probability 0.6
    probabilities[0, :, 12:15, 12:15] = np.array([0.3, 0.1, 0.6])[:, None, None]
    outcomes = instance_outcomes(probabilities, labels, CLASSES)
    assert sorted(outcomes) == [
        InstanceOutcome("door_lever", pytest.approx(0.6), False, 9),
        InstanceOutcome("door_panel", pytest.approx(0.8), True, 36),
    ]


def test_the_table_bins_raw_scores_and_shows_the_calibrated_confidence() -> None:
    outcomes = [
        InstanceOutcome("door_lever", 0.45, True, 10),
        InstanceOutcome("door_lever", 0.46, False, 10),
        InstanceOutcome("door_lever", 0.95, True, 10),
    ]
    calibration = ConfidenceCalibration.fit(outcomes)
    rows = calibration_table(outcomes, calibration)
    assert [(r["score_bin"], r["instances"], r["precision"]) for r in rows] == [
        ([0.4, 0.5], 2, 0.5),
        ([0.9, 1.0], 1, 1.0),
    ]
    assert rows[0]["mean_confidence"] == pytest.approx(0.5, abs=0.01)
