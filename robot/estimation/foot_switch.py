"""A virtual foot switch: foot load from the ankle force, with hysteresis and debounce."""

from __future__ import annotations

import math


class FootSwitch:
    """Decides whether a foot is in contact from the vertical load its ankle carries.

    The switch closes when the load has stayed above ``on_fraction`` of body weight for
    ``debounce_ticks`` ticks in a row, and opens when it has stayed below ``off_fraction`` as long;
    the gap between the two thresholds keeps a load near one of them from chattering.

    Args:
        body_weight_n: the robot's weight [N].
        on_fraction: load that closes the switch, as a fraction of body weight [-].
        off_fraction: load that opens the switch, as a fraction of body weight [-].
        debounce_ticks: consecutive ticks past a threshold before the switch changes [-].
        in_contact: the initial state.

    Raises:
        ValueError: the weight is not positive, ``off_fraction`` is not below ``on_fraction``, or
            ``debounce_ticks`` is below 1.
    """

    def __init__(
        self,
        body_weight_n: float,
        *,
        on_fraction: float = 0.2,
        off_fraction: float = 0.1,
        debounce_ticks: int = 3,
        in_contact: bool = True,
    ) -> None:
        if not body_weight_n > 0.0:
            raise ValueError(f"body weight must be positive, got {body_weight_n} N")
        if not 0.0 <= off_fraction < on_fraction:
            raise ValueError(
                f"need 0 <= off_fraction < on_fraction, got {off_fraction} and {on_fraction}"
            )
        if debounce_ticks < 1:
            raise ValueError(f"debounce_ticks must be at least 1, got {debounce_ticks}")
        self.on_threshold_n = on_fraction * body_weight_n
        self.off_threshold_n = off_fraction * body_weight_n
        self.debounce_ticks = debounce_ticks
        self._in_contact = in_contact
        self._ticks_past_threshold = 0

    @property
    def in_contact(self) -> bool:
        """The debounced state."""
        return self._in_contact

    def reset(self, in_contact: bool) -> None:
        """Sets the state and forgets the ticks counted towards a change."""
        self._in_contact = in_contact
        self._ticks_past_threshold = 0

    def update(self, vertical_load_n: float) -> bool:
        """Feeds one tick's load and returns the debounced state.

        Args:
            vertical_load_n: the force the foot pushes into the ground along world up [N].

        Raises:
            ValueError: the load is not finite.
        """
        if not math.isfinite(vertical_load_n):
            raise ValueError(f"foot load is not finite ({vertical_load_n})")
        if self._in_contact:
            past = vertical_load_n < self.off_threshold_n
        else:
            past = vertical_load_n > self.on_threshold_n
        self._ticks_past_threshold = self._ticks_past_threshold + 1 if past else 0
        if self._ticks_past_threshold >= self.debounce_ticks:
            self._in_contact = not self._in_contact
            self._ticks_past_threshold = 0
        return self._in_contact
