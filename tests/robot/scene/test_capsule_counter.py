"""The capsule counter: torch, numpy broadcast and the plain loop agree."""

from __future__ import annotations

import numpy as np
import pytest

from robot.scene.capsule_counter import count_in_vertical_capsules, count_in_vertical_capsules_loop


@pytest.fixture(scope="module")
def points() -> np.ndarray:
    rng = np.random.default_rng(0)
    return rng.uniform([-1.0, -1.0, 0.0], [1.0, 1.0, 2.0], size=(20000, 3))


@pytest.mark.parametrize("backend", ["torch", "numpy"])
def test_backends_count_what_the_loop_counts(points: np.ndarray, backend: str) -> None:
    angles = np.linspace(-np.pi / 2, np.pi / 2, 91)
    centers = 0.8 * np.stack([np.cos(angles), np.sin(angles)], axis=1)
    expected = count_in_vertical_capsules_loop(points, centers, 0.7, 1.3, 0.05)
    counts = count_in_vertical_capsules(points, centers, 0.7, 1.3, 0.05, backend)
    # torch counts in float32: a point on a capsule's surface may fall either way
    tolerance = 1 if backend == "torch" else 0
    assert np.abs(counts - expected).max() <= tolerance
    assert expected.min() > 0


def test_the_caps_are_round() -> None:
    points = np.array([[0.0, 0.0, 1.34], [0.029, 0.0, 1.34], [0.0, 0.0, 0.66], [0.049, 0.0, 1.0]])
    counts = count_in_vertical_capsules(points, np.zeros((1, 2)), 0.7, 1.3, 0.05, "numpy")
    # (0.029, 1.34) is just inside the top cap: sqrt(0.029² + 0.04²) < 0.05
    assert counts.tolist() == [4]
    points[1, 0] = 0.031
    assert count_in_vertical_capsules(points, np.zeros((1, 2)), 0.7, 1.3, 0.05).tolist() == [3]


def test_an_unknown_backend_is_refused() -> None:
    with pytest.raises(ValueError, match="known: torch, numpy"):
        count_in_vertical_capsules(np.zeros((1, 3)), np.zeros((1, 2)), 0.0, 1.0, 0.1, "jax")
