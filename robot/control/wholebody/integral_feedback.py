"""Bounded integral action for a task whose load the model does not know (a hand on a door)."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]


class IntegralFeedback:
    """Integrates task errors per key into a bounded acceleration offset.

    The QP's inverse dynamics knows nothing of what a hand touches, so a steady load (a lever's
    spring, a door's closer) leaves a steady tracking error: the PD term alone acts as a spring
    of stiffness ``kp`` times the task-space inertia. Adding ``ki`` times the integrated error
    removes that error; each component is clamped to ``limit`` so a blocked hand pushes with a
    bounded extra effort and nothing winds up without bound.

    Args:
        ki: integral gain [1/s^3].
        limit: the largest offset per component [m/s^2 or rad/s^2].
    """

    def __init__(self, ki: float, limit: float) -> None:
        if not (ki >= 0.0 and limit >= 0.0):
            raise ValueError(f"integral gain and limit must not be negative: {ki}, {limit}")
        self.ki = ki
        self.limit = limit
        self._integrals: dict[str, FloatArray] = {}

    def update(self, key: str, error: FloatArray, dt_s: float) -> FloatArray:
        """The offset for ``key`` after integrating ``error`` over ``dt_s``."""
        integral = self._integrals.get(key)
        if integral is None:
            integral = np.zeros_like(error, dtype=float)
        if self.ki > 0.0:
            integral = np.clip(integral + error * dt_s, -self.limit / self.ki, self.limit / self.ki)
        self._integrals[key] = integral
        return self.ki * integral

    def reset(self, keep: set[str] | frozenset[str] = frozenset()) -> None:
        """Forget every key but ``keep`` (tasks no longer commanded start from zero again)."""
        for key in set(self._integrals) - set(keep):
            del self._integrals[key]
