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

    With ``max_step_us``, a message more than that ahead of the newest is refused too
    (``time-jump``): one well-formed message from the far future would otherwise hold the stream
    (and a clock read from it) there. A real jump (a log played from later on) is followed the
    same way as a restart: ``restart_after`` messages in a row, each newer than the one before by
    at most ``max_step_us``.

    Args:
        restart_after: consecutive, increasing older messages that mean a restart.
        allow_same: pass a utime equal to the newest too (channels with several messages per
            tick, such as commands for both arms).
        max_step_us: the largest step ahead of the newest that passes [us]; None: any.
    """

    def __init__(
        self,
        restart_after: int = DEFAULT_RESTART_AFTER,
        allow_same: bool = False,
        max_step_us: int | None = None,
    ) -> None:
        if restart_after < 1:
            raise ValueError(f"restart_after must be at least 1, got {restart_after}")
        if max_step_us is not None and max_step_us <= 0:
            raise ValueError(f"max_step_us must be positive, got {max_step_us}")
        self.restart_after = restart_after
        self.allow_same = allow_same
        self.max_step_us = max_step_us
        self.newest_utime: int | None = None
        self._older_run: list[int] = []

    def check(self, message: Any) -> None:
        """Pass ``message`` or raise MessageRefused (reason ``out-of-order``)."""
        utime = int(message.utime)
        newest = self.newest_utime
        step = self.max_step_us
        in_reach = newest is None or step is None or utime - newest <= step
        if in_reach and (newest is None or utime > newest or (self.allow_same and utime == newest)):
            self.newest_utime = utime
            self._older_run.clear()
            return
        run = self._older_run
        if run and (utime <= run[-1] or (step is not None and utime - run[-1] > step)):
            run.clear()
        run.append(utime)
        if len(run) >= self.restart_after:
            self.newest_utime = utime
            run.clear()
            return
        if not in_reach:
            raise MessageRefused(
                "time-jump",
                f"utime {utime} is {(utime - (newest or 0)) / 1e6:.3g} s ahead of {newest}, more "
                f"than {(step or 0) / 1e6:g} s",
            )
        raise MessageRefused(
            "out-of-order", f"utime {utime} is not newer than {self.newest_utime} (a replay?)"
        )
