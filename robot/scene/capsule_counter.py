"""Points inside a few vertical capsules at once: crop to the capsules' slab, then broadcast.

Counting each capsule over the whole cloud costs K passes over N points; cropping once to the
box the capsules can reach and then testing the few points left against all K capsules in one
K x M broadcast is cheap for a handful of capsules (the recess check, the table's forward
sweeps). A sweep in yaw about a point has its own counter, ``yaw_capsule_sweep``. The crop is
numpy, column by column on the survivors; the broadcast runs in torch (on CUDA when present,
else on the CPU) or in numpy, the reference.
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
) -> npt.NDArray[np.int64]:
    """How many points lie within ``radius_m`` of each vertical segment.

    Args:
        points_m: N x 3 points [m].
        centers_xy_m: K x 2 axis positions of the capsules [m].
        z_min_m: bottom of every segment [m].
        z_max_m: top of every segment [m].
        radius_m: capsule radius [m].
        backend: ``torch`` or ``numpy``.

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
    near = _cropped(np.asarray(points_m, dtype=float), z_min_m, z_max_m, radius_m, low, high)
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
) -> FloatArray:
    # one column at a time, each test on the survivors of the last: a few passes over the cloud
    z = points[:, 2]
    near = points[(z >= z_min_m - radius_m) & (z <= z_max_m + radius_m)]
    x = near[:, 0]
    near = near[(x >= low[0]) & (x <= high[0])]
    y = near[:, 1]
    return near[(y >= low[1]) & (y <= high[1])]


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
