"""Refusing messages whose utime goes backwards (replays), while following a sender's restart."""

from __future__ import annotations

from typing import Any

from lcmtypes.message_checks import MessageRefused

DEFAULT_RESTART_AFTER = 10


class UtimeOrder:
    """Passes a message only when its ``utime`` is newer than the newest passed so far.

    A replayed or duplicated message is refused (``out-of-order``). A sender that restarts its
    clock (a sim reset) sends only older utimes from then on: after ``restart_after`` of them in
    a row, each newer than the one before, the new timeline is followed. A replay mixed into live
    traffic never gets that far.

    Args:
        restart_after: consecutive, increasing older messages that mean a restart.
        allow_same: pass a utime equal to the newest too (channels with several messages per
            tick, such as commands for both arms).
    """

    def __init__(
        self, restart_after: int = DEFAULT_RESTART_AFTER, allow_same: bool = False
    ) -> None:
        if restart_after < 1:
            raise ValueError(f"restart_after must be at least 1, got {restart_after}")
        self.restart_after = restart_after
        self.allow_same = allow_same
        self.newest_utime: int | None = None
        self._older_run: list[int] = []

    def check(self, message: Any) -> None:
        """Pass ``message`` or raise MessageRefused (reason ``out-of-order``)."""
        utime = int(message.utime)
        newest = self.newest_utime
        if newest is None or utime > newest or (self.allow_same and utime == newest):
            self.newest_utime = utime
            self._older_run.clear()
            return
        if self._older_run and utime <= self._older_run[-1]:
            self._older_run.clear()
        self._older_run.append(utime)
        if len(self._older_run) >= self.restart_after:
            self.newest_utime = utime
            self._older_run.clear()
            return
        raise MessageRefused(
            "out-of-order", f"utime {utime} is not newer than {self.newest_utime} (a replay?)"
        )
