"""The convex support polygon of the contact points, and keeping a CMP inside it."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]


def convex_hull(points_xy: FloatArray) -> FloatArray:
    """The hull's vertices in counter-clockwise order (Andrew's monotone chain)."""
    points = np.unique(np.round(np.asarray(points_xy, dtype=float), 9), axis=0)
    if len(points) < 3:
        return points
    order = np.lexsort((points[:, 1], points[:, 0]))
    points = points[order]

    def half(sequence: FloatArray) -> list[FloatArray]:
        chain: list[FloatArray] = []
        for point in sequence:
            while len(chain) >= 2 and _cross(chain[-2], chain[-1], point) <= 0.0:
                chain.pop()
            chain.append(point)
        return chain

    lower, upper = half(points), half(points[::-1])
    return np.array(lower[:-1] + upper[:-1])


def _cross(o: FloatArray, a: FloatArray, b: FloatArray) -> float:
    return float((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))


def shrink(hull: FloatArray, margin_m: float) -> FloatArray:
    """The hull moved ``margin_m`` towards its centroid, never past it."""
    centroid = hull.mean(axis=0)
    offsets = hull - centroid
    lengths = np.linalg.norm(offsets, axis=1, keepdims=True)
    scale = np.clip(1.0 - margin_m / np.maximum(lengths, 1e-9), 0.0, 1.0)
    return np.asarray(centroid + offsets * scale)


def project_into(hull: FloatArray, point_xy: FloatArray) -> FloatArray:
    """The point if it lies inside the hull, else the nearest point of the hull's boundary."""
    point = np.asarray(point_xy, dtype=float)
    if len(hull) < 3:
        return np.asarray(hull.mean(axis=0)) if len(hull) else point
    edges_from = hull
    edges_to = np.roll(hull, -1, axis=0)
    edge = edges_to - edges_from
    relative = point - edges_from
    inside = np.all(edge[:, 0] * relative[:, 1] - edge[:, 1] * relative[:, 0] >= 0.0)
    if inside:
        return point
    t = np.clip(np.sum(relative * edge, axis=1) / np.sum(edge * edge, axis=1), 0.0, 1.0)
    nearest = edges_from + t[:, np.newaxis] * edge
    return np.asarray(nearest[np.argmin(np.linalg.norm(nearest - point, axis=1))])
