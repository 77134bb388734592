"""Points inside many vertical capsules at once: crop to the capsules' slab, then broadcast.

Counting each capsule over the whole cloud costs K passes over N points; cropping once to the
region the capsules can reach and then testing the few points left against all K capsules in one
K x M broadcast is what makes a 100-capsule sweep cheap (DESIGN §12: 6 ms instead of 850 ms).
The crop is numpy, column by column on the survivors; the broadcast runs in torch (on CUDA when
present, else on the CPU) or in numpy, the reference.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
BACKENDS = ("torch", "numpy")


def _torch() -> Any:
    import torch

    return torch


def torch_device() -> str:
    """``cuda`` when torch sees a GPU, else ``cpu``."""
    return "cuda" if _torch().cuda.is_available() else "cpu"


def count_in_vertical_capsules(
    points_m: FloatArray,
    centers_xy_m: FloatArray,
    z_min_m: float,
    z_max_m: float,
    radius_m: float,
    backend: str = "torch",
    pivot_xy_m: FloatArray | None = None,
) -> npt.NDArray[np.int64]:
    """How many points lie within ``radius_m`` of each vertical segment.

    Args:
        points_m: N x 3 points [m].
        centers_xy_m: K x 2 axis positions of the capsules [m].
        z_min_m: bottom of every segment [m].
        z_max_m: top of every segment [m].
        radius_m: capsule radius [m].
        backend: ``torch`` or ``numpy``.
        pivot_xy_m: for a sweep about a point: the points are first cropped to the ring about
            it that the capsules cover, not just to the capsules' bounding box [m].

    Returns:
        K counts.

    Raises:
        ValueError: an unknown backend.
    """
    if backend not in BACKENDS:
        raise ValueError(f"unknown capsule counter backend {backend!r}; known: torch, numpy")
    centers = np.asarray(centers_xy_m, dtype=float).reshape(-1, 2)
    low = centers.min(axis=0) - radius_m
    high = centers.max(axis=0) + radius_m
    ring: tuple[np.ndarray, float, float] | None = None
    if pivot_xy_m is not None:
        pivot = np.asarray(pivot_xy_m, dtype=float)
        distances = np.linalg.norm(centers - pivot, axis=1)
        inner = max(float(distances.min()) - radius_m, 0.0)
        ring = (pivot, inner**2, (float(distances.max()) + radius_m) ** 2)
    near = _cropped(np.asarray(points_m, dtype=float), z_min_m, z_max_m, radius_m, low, high, ring)
    if backend == "numpy":
        dz = np.maximum(np.maximum(z_min_m - near[:, 2], near[:, 2] - z_max_m), 0.0)
        dx = near[None, :, 0] - centers[:, 0, None]
        dy = near[None, :, 1] - centers[:, 1, None]
        inside = dx * dx + dy * dy + (dz * dz)[None, :] <= radius_m * radius_m
        return inside.sum(axis=1).astype(np.int64)
    torch = _torch()
    device = torch_device()
    p = torch.as_tensor(near.astype(np.float32), device=device)
    c = torch.as_tensor(centers.astype(np.float32), device=device)
    dz = torch.clamp(torch.maximum(z_min_m - p[:, 2], p[:, 2] - z_max_m), min=0.0)
    d2 = torch.cdist(c, p[:, :2]).square() + (dz * dz)[None, :]
    return (d2 <= radius_m * radius_m).sum(dim=1).cpu().numpy().astype(np.int64)


def _cropped(
    points: FloatArray,
    z_min_m: float,
    z_max_m: float,
    radius_m: float,
    low: FloatArray,
    high: FloatArray,
    ring: tuple[FloatArray, float, float] | None,
) -> FloatArray:
    # one column at a time, each test on the survivors of the last: a few passes over the cloud
    z = points[:, 2]
    near = points[(z >= z_min_m - radius_m) & (z <= z_max_m + radius_m)]
    x = near[:, 0]
    near = near[(x >= low[0]) & (x <= high[0])]
    y = near[:, 1]
    near = near[(y >= low[1]) & (y <= high[1])]
    if ring is not None:
        offset = near[:, :2] - ring[0]
        d2 = offset[:, 0] ** 2 + offset[:, 1] ** 2
        near = near[(d2 >= ring[1]) & (d2 <= ring[2])]
    return near


def count_in_vertical_capsules_loop(
    points_m: FloatArray,
    centers_xy_m: FloatArray,
    z_min_m: float,
    z_max_m: float,
    radius_m: float,
) -> npt.NDArray[np.int64]:
    """The plain numpy loop the benchmark compares with: each capsule over every point."""
    p = np.asarray(points_m)
    counts = []
    for cx, cy in np.asarray(centers_xy_m, dtype=float).reshape(-1, 2):
        dz = np.maximum(np.maximum(z_min_m - p[:, 2], p[:, 2] - z_max_m), 0.0)
        d2 = (p[:, 0] - cx) ** 2 + (p[:, 1] - cy) ** 2 + dz**2
        counts.append(int(np.count_nonzero(d2 <= radius_m * radius_m)))
    return np.array(counts, dtype=np.int64)
