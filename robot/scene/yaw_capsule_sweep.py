"""Points inside a vertical capsule swept in yaw about a pivot, counted in O(points + yaws).

A point at distance rho and bearing phi from the pivot lies inside the capsule at yaw theta
(axis at the sweep radius R from the pivot, segment z_min..z_max, radius r) when
``R² + rho² - 2 R rho cos(theta - phi) + dz² <= r²``, dz being its height outside the segment:
that is ``|theta - phi| <= alpha``, with ``cos(alpha) = (R² + rho² + dz² - r²) / (2 R rho)``.
So each point covers one interval of yaw samples; a difference array adds the intervals up,
instead of testing every point against every capsule.

The cloud is first cropped, in numpy for both backends, to the height band and the ring about
the pivot that the capsules can reach: the crop reads the cloud's z column once and gathers the
few survivors' x and y, which is what bounds the cost on a large cloud. The intervals are then
counted in torch (on CUDA when present, else on the CPU) or in numpy; both work in float64, so
they agree with ``count_in_vertical_capsules_loop`` (the plain test, capsule by capsule) except
for a point within rounding of a capsule's surface.
"""

from __future__ import annotations

import math
from types import ModuleType
from typing import Any

import numpy as np
import numpy.typing as npt

from robot.scene.capsule_counter import BACKENDS, torch_device

FloatArray = npt.NDArray[np.float64]


def count_in_yaw_swept_capsules(
    points_m: FloatArray,
    pivot_xy_m: FloatArray,
    sweep_radius_m: float,
    first_yaw_rad: float,
    yaw_step_rad: float,
    samples: int,
    z_min_m: float,
    z_max_m: float,
    radius_m: float,
    backend: str = "torch",
) -> npt.NDArray[np.int64]:
    """How many points lie in each capsule of a yaw sweep.

    Capsule k's axis is at ``pivot + sweep_radius * (cos(yaw_k), sin(yaw_k))`` with
    ``yaw_k = first_yaw + k * yaw_step``, its segment from ``z_min_m`` to ``z_max_m``.

    Args:
        points_m: N x 3 points [m].
        pivot_xy_m: the sweep's centre [m].
        sweep_radius_m: capsule axis from the pivot, > 0 [m].
        first_yaw_rad: yaw of the first capsule [rad].
        yaw_step_rad: yaw between neighbours, > 0 [rad].
        samples: how many capsules, >= 1, spanning less than a full turn [-].
        z_min_m: bottom of every segment [m].
        z_max_m: top of every segment [m].
        radius_m: capsule radius, > 0 [m].
        backend: ``torch`` or ``numpy``.

    Returns:
        ``samples`` counts.

    Raises:
        ValueError: an unknown backend, or a sweep that is not one (a radius, step or count out
            of range, or a span of a full turn or more).
    """
    if backend not in BACKENDS:
        raise ValueError(f"unknown capsule counter backend {backend!r}; known: torch, numpy")
    if sweep_radius_m <= 0.0 or radius_m <= 0.0 or yaw_step_rad <= 0.0 or samples < 1:
        raise ValueError(
            "a yaw sweep needs sweep_radius_m > 0, radius_m > 0, yaw_step_rad > 0 and "
            f"samples >= 1; got {sweep_radius_m}, {radius_m}, {yaw_step_rad} and {samples}"
        )
    if (samples - 1) * yaw_step_rad >= 2.0 * math.pi:
        raise ValueError(
            f"{samples} yaw samples {yaw_step_rad} rad apart span a full turn or more; "
            "use fewer samples or a smaller step"
        )
    near = _ring_and_band(
        np.asarray(points_m),
        np.asarray(pivot_xy_m, dtype=float),
        sweep_radius_m,
        z_min_m - radius_m,
        z_max_m + radius_m,
        radius_m,
    )
    if backend == "numpy":
        return _count_intervals(
            np, near, sweep_radius_m, first_yaw_rad, yaw_step_rad, samples, z_min_m, z_max_m,
            radius_m,
        )
    torch = _torch()
    tensor = torch.as_tensor(near, dtype=torch.float64, device=torch_device())
    counts = _count_intervals(
        torch, tensor, sweep_radius_m, first_yaw_rad, yaw_step_rad, samples, z_min_m, z_max_m,
        radius_m,
    )
    return counts.cpu().numpy().astype(np.int64)


def _torch() -> ModuleType:
    import torch

    return torch


def _ring_and_band(
    points: FloatArray,
    pivot: FloatArray,
    sweep_radius_m: float,
    z_low_m: float,
    z_high_m: float,
    radius_m: float,
) -> FloatArray:
    """The points within the band's heights and the ring's radii, as an M x 3 array of
    (x - pivot_x, y - pivot_y, z)."""
    # one strided read of z over the whole cloud (a copy: two strided comparisons cost more);
    # everything after it works on the survivors
    z = points[:, 2].copy()
    band = np.flatnonzero((z >= z_low_m) & (z <= z_high_m))
    flat = points.reshape(-1)
    base = 3 * band
    dx = flat.take(base) - pivot[0]
    dy = flat.take(base + 1) - pivot[1]
    rho2 = dx * dx
    rho2 += dy * dy
    inner = max(sweep_radius_m - radius_m, 0.0) ** 2
    ring = np.flatnonzero((rho2 >= inner) & (rho2 <= (sweep_radius_m + radius_m) ** 2))
    return np.stack([dx.take(ring), dy.take(ring), flat.take(base.take(ring) + 2)], axis=1)


def _count_intervals(
    xp: Any,
    near: Any,
    sweep_radius_m: float,
    first_yaw_rad: float,
    yaw_step_rad: float,
    samples: int,
    z_min_m: float,
    z_max_m: float,
    radius_m: float,
) -> Any:
    """The counts by difference array; ``xp`` is numpy or torch, ``near`` from _ring_and_band."""
    dx, dy, z = near[:, 0], near[:, 1], near[:, 2]
    dz = xp.clip(xp.maximum(z_min_m - z, z - z_max_m), 0.0, None)
    rho = xp.sqrt(dx * dx + dy * dy)
    numerator = sweep_radius_m**2 + rho * rho + dz * dz - radius_m**2
    # rho = 0 (possible only when the capsule reaches the pivot): in all capsules or in none
    cosine = xp.where(
        rho > 0.0,
        numerator / xp.clip(2.0 * sweep_radius_m * rho, 1e-300, None),
        xp.where(numerator <= 0.0, -2.0, 2.0),
    )
    everywhere = int((cosine <= -1.0).sum())
    partly = (cosine > -1.0) & (cosine <= 1.0)
    half_width = xp.arccos(cosine[partly])
    bearing = xp.remainder(xp.arctan2(dy[partly], dx[partly]) - first_yaw_rad, 2.0 * math.pi)
    # the interval may show in the sampled span once, shifted by a turn either way
    difference = xp.zeros(samples + 1, dtype=xp.int64, **_device_of(xp, near))
    for shift in (-2.0 * math.pi, 0.0, 2.0 * math.pi):
        first = xp.clip(xp.ceil((bearing + shift - half_width) / yaw_step_rad), 0, None)
        last = xp.clip(xp.floor((bearing + shift + half_width) / yaw_step_rad), None, samples - 1)
        hit = first <= last
        difference += xp.bincount(_as_index(xp, first[hit]), minlength=samples + 1)
        difference -= xp.bincount(_as_index(xp, last[hit]) + 1, minlength=samples + 1)
    return xp.cumsum(difference, 0)[:samples] + everywhere


def _device_of(xp: Any, array: Any) -> dict[str, Any]:
    return {} if xp is np else {"device": array.device}


def _as_index(xp: Any, values: Any) -> Any:
    return values.astype(np.int64) if xp is np else values.long()
