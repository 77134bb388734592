"""The convex support polygon of the contact points, and keeping a CMP inside it."""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]


def convex_hull(points_xy: FloatArray) -> FloatArray:
    """The hull's vertices in counter-clockwise order (Andrew's monotone chain).

    Plain Python floats: for the handful of sole corners this is far cheaper than numpy.
    """
    points = sorted({(round(x, 9), round(y, 9)) for x, y in np.asarray(points_xy).tolist()})
    if len(points) < 3:
        return np.array(points, dtype=float).reshape(-1, 2)

    def half(sequence: list[tuple[float, float]]) -> list[tuple[float, float]]:
        chain: list[tuple[float, float]] = []
        for point in sequence:
            while len(chain) >= 2 and _cross(chain[-2], chain[-1], point) <= 0.0:
                chain.pop()
            chain.append(point)
        return chain

    lower, upper = half(points), half(points[::-1])
    return np.array(lower[:-1] + upper[:-1], dtype=float)


def _cross(o: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def shrink(hull: FloatArray, margin_m: float) -> FloatArray:
    """The counter-clockwise hull with every edge moved ``margin_m`` inwards.

    A hull too small for the margin shrinks to its centroid.
    """
    count = len(hull)
    if count < 3 or margin_m <= 0.0:
        return np.asarray(hull, dtype=float)
    vertices = [(x, y) for x, y in np.asarray(hull, dtype=float).tolist()]
    lines = []  # inward unit normal and offset of each edge, moved in by the margin
    for i in range(count):
        (x0, y0), (x1, y1) = vertices[i], vertices[(i + 1) % count]
        length = math.hypot(x1 - x0, y1 - y0)
        nx, ny = -(y1 - y0) / length, (x1 - x0) / length
        lines.append((nx, ny, nx * x0 + ny * y0 + margin_m))
    shrunk = []
    for i in range(count):
        a1, b1, c1 = lines[i - 1]
        a2, b2, c2 = lines[i]
        det = a1 * b2 - a2 * b1
        if abs(det) < 1e-12:
            continue
        shrunk.append(((c1 * b2 - c2 * b1) / det, (a1 * c2 - a2 * c1) / det))
    inside = all(a * x + b * y >= c - 1e-9 for x, y in shrunk for a, b, c in lines)
    if len(shrunk) < 3 or not inside:
        return np.asarray(hull.mean(axis=0, keepdims=True))
    return np.array(shrunk, dtype=float)


def project_into(hull: FloatArray, point_xy: FloatArray) -> FloatArray:
    """The point if it lies inside the hull, else the nearest point of the hull's boundary."""
    point = np.asarray(point_xy, dtype=float)
    count = len(hull)
    if count < 3:
        return np.asarray(hull.mean(axis=0)) if count else point
    px, py = float(point[0]), float(point[1])
    vertices = [(x, y) for x, y in np.asarray(hull, dtype=float).tolist()]
    best: tuple[float, float, float] | None = None
    inside = True
    for i in range(count):
        (x0, y0), (x1, y1) = vertices[i], vertices[(i + 1) % count]
        ex, ey = x1 - x0, y1 - y0
        rx, ry = px - x0, py - y0
        if ex * ry - ey * rx < 0.0:
            inside = False
        t = min(max((rx * ex + ry * ey) / (ex * ex + ey * ey), 0.0), 1.0)
        nx, ny = x0 + t * ex, y0 + t * ey
        distance = math.hypot(nx - px, ny - py)
        if best is None or distance < best[0]:
            best = (distance, nx, ny)
    if inside or best is None:
        return point
    return np.array([best[1], best[2]])
