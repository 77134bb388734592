"""One object seen again and again: its filtered position, its history and its acceptance."""

from __future__ import annotations

import collections
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class DetectionSettings:
    """How detections become persistent objects (IHMC's ``DetectionManagerSettings`` values).

    Attributes:
        match_distance_m: a detection matches an object of its class no further than this [m].
        position_alpha: weight of a new detection in the position filter [-].
        history_s: the window the rate and mean confidence are taken over [s].
        stable_rate_hz: an object is established once seen more often than this [Hz].
        stable_confidence: ... and with a mean confidence at least this [-].
        accepted_confidence: an established object stays so while its mean confidence is at
            least this [-].
        deletion_timeout_s: an object unseen this long is deleted (frozen ones are kept) [s].
    """

    match_distance_m: float = 1.0
    position_alpha: float = 0.2
    history_s: float = 1.0
    stable_rate_hz: float = 5.0
    stable_confidence: float = 0.75
    accepted_confidence: float = 0.4
    deletion_timeout_s: float = 2.0


class PersistentDetection:
    """An object of one class built from the detections matched to it.

    Args:
        class_name: the detection class.
        time_s: robot time of the first detection [s].
        position_m: its centroid in world [m].
        confidence: its confidence [-].
        settings: the acceptance rules.
    """

    def __init__(
        self,
        class_name: str,
        time_s: float,
        position_m: FloatArray,
        confidence: float,
        settings: DetectionSettings,
    ) -> None:
        self.class_name = class_name
        self.settings = settings
        self.position_m = np.asarray(position_m, dtype=float).copy()
        self.first_seen_s = time_s
        self.last_seen_s = time_s
        self.history: collections.deque[tuple[float, float]] = collections.deque()
        self.is_established = False
        self.frozen = False
        self.scene_name: str | None = None
        self.history.append((time_s, confidence))

    def add(self, time_s: float, position_m: FloatArray, confidence: float) -> None:
        """One more detection of this object; a frozen object keeps its position."""
        if not self.frozen:
            alpha = self.settings.position_alpha
            self.position_m = (1.0 - alpha) * self.position_m + alpha * np.asarray(position_m)
        self.last_seen_s = max(self.last_seen_s, time_s)
        self.history.append((time_s, confidence))

    @property
    def mean_confidence(self) -> float:
        """Mean confidence over the history window; 0 with no history [-]."""
        if not self.history:
            return 0.0
        return float(np.mean([confidence for _, confidence in self.history]))

    def rate_hz(self) -> float:
        """Detections per second over the history window [Hz]."""
        return len(self.history) / self.settings.history_s

    def update(self, now_s: float) -> None:
        """Drops history older than the window and decides acceptance."""
        settings = self.settings
        while self.history and self.history[0][0] < now_s - settings.history_s:
            self.history.popleft()
        if not self.history:
            return
        if self.is_established:
            self.is_established = self.mean_confidence >= settings.accepted_confidence
        else:
            self.is_established = (
                self.rate_hz() > settings.stable_rate_hz
                and self.mean_confidence >= settings.stable_confidence
            )

    def expired(self, now_s: float) -> bool:
        """Whether it has been unseen past the deletion timeout (never while frozen)."""
        return not self.frozen and now_s - self.last_seen_s > self.settings.deletion_timeout_s
