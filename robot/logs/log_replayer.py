"""Plays an LCM event log back onto LCM at its recorded pace, scaled, windowed and filtered."""

from __future__ import annotations

import re
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import lcm

from behaviors.errors import StackError

US = 1e6
WAIT_SLICE_S = 0.05


class LogReplayError(StackError):
    """A log cannot be replayed as asked."""


@dataclass(frozen=True)
class ReplayWindow:
    """Which part of a log to play, and how fast.

    Attributes:
        start_s: where to begin, from the log's first event [s].
        end_s: where to stop, from the log's first event [s]; None: the end.
        speed: playback speed (2.0 plays twice as fast).
        channels: a regular expression a channel must match in full to be played.
    """

    start_s: float = 0.0
    end_s: float | None = None
    speed: float = 1.0
    channels: str = ".*"

    def __post_init__(self) -> None:
        if not self.speed > 0:
            raise LogReplayError(f"speed {self.speed}: it must be above 0")
        if self.start_s < 0 or (self.end_s is not None and self.end_s <= self.start_s):
            raise LogReplayError(
                f"window {self.start_s} s to {self.end_s} s: start >= 0 and end after start"
            )
        try:
            re.compile(self.channels)
        except re.error as error:
            raise LogReplayError(f"channels {self.channels!r}: {error}") from None


def open_log(path: Path) -> Any:
    """An ``lcm.EventLog`` for reading; LogReplayError when it is missing or not a log."""
    if not path.is_file():
        raise LogReplayError(f"no log file {path}")
    try:
        log = lcm.EventLog(str(path), "r")
        first = log.read_next_event()
    except (OSError, ValueError) as error:
        raise LogReplayError(f"{path}: not an LCM event log ({error})") from None
    if first is None:
        raise LogReplayError(f"{path}: the log has no events")
    log.seek(0)
    return log


def windowed_events(log: Any, window: ReplayWindow) -> Iterator[tuple[float, Any]]:
    """(time from the log's first event [s], event) for each event the window plays, in order."""
    log.seek(0)
    first = log.read_next_event()
    if first is None:
        return
    first_us = first.timestamp
    pattern = re.compile(window.channels)
    if window.start_s > 0:
        log.seek_to_timestamp(first_us + round(window.start_s * US))  # approximate: filter below
    else:
        log.seek(0)
    while (event := log.read_next_event()) is not None:
        offset_s = (event.timestamp - first_us) / US
        if offset_s < window.start_s:
            continue
        if window.end_s is not None and offset_s > window.end_s:
            return
        if pattern.fullmatch(event.channel):
            yield offset_s, event


class LogReplayer:
    """Publishes a log's events at their recorded pace (over ``speed``).

    Args:
        lc: the LCM handle to publish on.
        log: an open ``lcm.EventLog``.
        window: what to play.
        loop: start over at the window's beginning when it ends.
        monotonic: the clock that paces playback [s].
        sleep: waits a number of seconds.
    """

    def __init__(
        self,
        lc: Any,
        log: Any,
        window: ReplayWindow,
        loop: bool = False,
        monotonic: Callable[[], float] = time.monotonic,
        sleep: Callable[[float], None] = time.sleep,
    ) -> None:
        self.lc = lc
        self.log = log
        self.window = window
        self.loop = loop
        self.monotonic = monotonic
        self.sleep = sleep
        self.published = 0
        self.passes = 0
        self._stopping = False

    def stop(self) -> None:
        """Finish at the next event (safe from a signal handler)."""
        self._stopping = True

    def run(self) -> int:
        """Play until the window ends (every pass with ``loop``) or ``stop``; messages sent."""
        while not self._stopping:
            started_s = self.monotonic()
            played = 0
            for offset_s, event in windowed_events(self.log, self.window):
                due_s = started_s + (offset_s - self.window.start_s) / self.window.speed
                if not self._wait_until(due_s):
                    return self.published
                self.lc.publish(event.channel, event.data)
                self.published += 1
                played += 1
            self.passes += 1
            if not self.loop or played == 0:
                break
        return self.published

    def _wait_until(self, due_s: float) -> bool:
        while not self._stopping:
            remaining_s = due_s - self.monotonic()
            if remaining_s <= 0:
                return True
            self.sleep(min(remaining_s, WAIT_SLICE_S))
        return False
