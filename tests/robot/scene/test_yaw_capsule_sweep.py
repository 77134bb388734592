"""The yaw sweep's interval counting agrees with the plain capsule-by-capsule test."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robot.scene.capsule_counter import count_in_vertical_capsules_loop
from robot.scene.yaw_capsule_sweep import count_in_yaw_swept_capsules


def _centers(pivot: np.ndarray, radius: float, first: float, step: float, samples: int):
    yaws = first + step * np.arange(samples)
    return pivot + radius * np.stack([np.cos(yaws), np.sin(yaws)], axis=1)


@pytest.mark.parametrize("backend", ["torch", "numpy"])
@pytest.mark.parametrize("seed", range(12))
def test_a_random_sweep_counts_what_the_loop_counts(backend: str, seed: int) -> None:
    rng = np.random.default_rng(seed)
    points = rng.uniform([-1.2, -1.2, 0.0], [1.2, 1.2, 2.0], size=(20000, 3))
    pivot = rng.uniform(-0.2, 0.2, 2)
    sweep_radius = rng.uniform(0.05, 1.0)
    radius = rng.uniform(0.02, 0.3)
    samples = int(rng.integers(1, 150))
    # from a few degrees up to nearly a full turn, starting anywhere
    step = rng.uniform(0.001, 0.999 * 2.0 * math.pi / samples)
    first = rng.uniform(-4.0, 4.0)
    centers = _centers(pivot, sweep_radius, first, step, samples)
    expected = count_in_vertical_capsules_loop(points, centers, 0.7, 1.3, radius)
    counts = count_in_yaw_swept_capsules(
        points, pivot, sweep_radius, first, step, samples, 0.7, 1.3, radius, backend
    )
    np.testing.assert_array_equal(counts, expected)


@pytest.mark.parametrize("backend", ["torch", "numpy"])
def test_the_door_sweep_counts_what_the_loop_counts(backend: str) -> None:
    # the door frame's sweep: 97 yaws over a half turn, a post-sized capsule, a dense cloud
    rng = np.random.default_rng(7)
    points = rng.uniform([0.0, -1.5, 0.0], [3.0, 1.5, 2.2], size=(200000, 3))
    pivot = np.array([1.5, 0.445])
    first = -math.pi
    centers = _centers(pivot, 0.945, first, math.pi / 96, 97)
    expected = count_in_vertical_capsules_loop(points, centers, 0.7, 1.3, 0.07)
    counts = count_in_yaw_swept_capsules(
        points, pivot, 0.945, first, math.pi / 96, 97, 0.7, 1.3, 0.07, backend
    )
    np.testing.assert_array_equal(counts, expected)
    assert expected.min() > 0


def test_a_capsule_reaching_the_pivot_counts_points_on_it_everywhere() -> None:
    # on the pivot's axis, inside every capsule of a sweep whose radius is below the capsule's
    points = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 1.4], [0.3, 0.0, 1.0]])
    counts = count_in_yaw_swept_capsules(
        points, np.zeros(2), 0.05, 0.0, math.pi / 2, 4, 0.7, 1.3, 0.1, "numpy"
    )
    expected = count_in_vertical_capsules_loop(
        points, _centers(np.zeros(2), 0.05, 0.0, math.pi / 2, 4), 0.7, 1.3, 0.1
    )
    assert counts.tolist() == expected.tolist() == [1, 1, 1, 1]


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        ((0.0, 0.0, 0.1, 10, 0.7, 1.3, 0.05, "numpy"), "sweep_radius_m > 0"),
        ((1.0, 0.0, 0.0, 10, 0.7, 1.3, 0.05, "numpy"), "yaw_step_rad > 0"),
        ((1.0, 0.0, 0.1, 0, 0.7, 1.3, 0.05, "numpy"), "samples >= 1"),
        ((1.0, 0.0, math.pi / 4, 9, 0.7, 1.3, 0.05, "numpy"), "full turn"),
        ((1.0, 0.0, 0.1, 10, 0.7, 1.3, 0.05, "jax"), "known: torch, numpy"),
    ],
)
def test_a_sweep_that_is_not_one_is_refused(arguments: tuple, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        count_in_yaw_swept_capsules(np.zeros((1, 3)), np.zeros(2), *arguments)
