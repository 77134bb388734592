"""The clock ping/pong protocol between replicas, pure: times in, messages and samples out."""

from __future__ import annotations

import math
from typing import NamedTuple

from behaviors.sync.clock_offset_estimator import ClockOffsetEstimator

PEER_TIMEOUT_S = 1.0
"""A peer unheard for this long is offline [s]."""

_DEADLINE_TOLERANCE_S = 1e-6


class PingRequest(NamedTuple):
    """A clock probe (CLOCK_PING); one field per field of `lcmtypes.clock_ping_t`.

    The LCM adapter copies sender_id and sequence, writes t1 in microseconds, sets utime = t1 [us]
    and t2 = t3 = t4 = 0, and reads them back the same way.

    Attributes:
        sender_id: random 64-bit replica id of the pinger [-] (clock_ping_t.sender_id).
        sequence: increments per ping of this sender [-] (clock_ping_t.sequence).
        t1: pinger's clock when sending [s] (clock_ping_t.t1 [us]).
    """

    sender_id: int
    sequence: int
    t1: float


class PongReply(NamedTuple):
    """The answer to a ping (CLOCK_PONG); one field per field of `lcmtypes.clock_pong_t`.

    The LCM adapter copies the ids and the sequence, writes t1, t2 and t3 in microseconds, sets
    utime = t3 [us] and t4 = 0; the pinger supplies t4 itself, as its clock when the pong arrives.

    Attributes:
        sender_id: replica id of the responder [-] (clock_pong_t.sender_id).
        requester_id: sender_id of the ping answered [-] (clock_pong_t.requester_id).
        sequence: sequence of the ping answered [-] (clock_pong_t.sequence).
        t1: copied from the ping: pinger's clock at ping sent [s] (clock_pong_t.t1 [us]).
        t2: responder's clock at ping received [s] (clock_pong_t.t2 [us]).
        t3: responder's clock at pong sent [s] (clock_pong_t.t3 [us]).
    """

    sender_id: int
    requester_id: int
    sequence: int
    t1: float
    t2: float
    t3: float


class ClockPinger:
    """Sends pings at a fixed period and turns the matching pongs into estimator samples.

    It tracks one responder: the one given as peer_id, or else the first to answer, replaced by
    another responder only once it has been offline for PEER_TIMEOUT_S (a restarted robot comes
    back with a new id and a new clock, so the estimator then starts afresh).

    Args:
        sender_id: this replica's random 64-bit id [-].
        period_s: time between pings [s] (0.2 s: 5 Hz).
        peer_id: the only responder to listen to, or None to follow whichever answers.
        estimator: where samples go; a default ClockOffsetEstimator if None.
        max_outstanding: pings remembered while awaiting their pong; older ones are forgotten
            and their late pongs ignored.
    """

    def __init__(
        self,
        sender_id: int,
        period_s: float = 0.2,
        peer_id: int | None = None,
        estimator: ClockOffsetEstimator | None = None,
        max_outstanding: int = 32,
    ) -> None:
        if not (math.isfinite(period_s) and period_s > 0.0):
            raise ValueError(f"period_s must be a positive number of seconds, got {period_s!r}")
        if max_outstanding < 1:
            raise ValueError(f"max_outstanding must be at least 1, got {max_outstanding!r}")
        self.sender_id = sender_id
        self.period_s = period_s
        self.estimator = estimator if estimator is not None else ClockOffsetEstimator()
        self._peer_fixed = peer_id is not None
        self._responder_id = peer_id
        self._max_outstanding = max_outstanding
        self._outstanding: dict[int, float] = {}  # sequence -> t1, oldest first
        self._next_sequence = 0
        self._last_ping_s: float | None = None
        self._next_ping_s: float | None = None
        self._last_heard_s: float | None = None

    @property
    def responder_id(self) -> int | None:
        """Id of the responder whose clock the estimator tracks; None until one answers."""
        return self._responder_id

    @property
    def last_heard_s(self) -> float | None:
        """Local time of the last pong accepted from the responder [s]; None before the first."""
        return self._last_heard_s

    def due(self, now_local: float) -> bool:
        """Whether a ping should be sent at local time now_local [s]."""
        if self._next_ping_s is None or self._last_ping_s is None:
            return True
        # A local clock stepped backwards would otherwise silence the pinger until it caught up.
        if now_local < self._last_ping_s:
            return True
        # Loop times summed in floats land a hair before the deadline; that is still on time.
        return now_local >= self._next_ping_s - _DEADLINE_TOLERANCE_S

    def make_ping(self, now_local: float) -> PingRequest:
        """Builds the next ping, stamped t1 = now_local [s], and remembers it for its pong."""
        sequence = self._next_sequence
        self._next_sequence += 1
        self._outstanding[sequence] = now_local
        while len(self._outstanding) > self._max_outstanding:
            del self._outstanding[next(iter(self._outstanding))]
        # Deadlines advance by whole periods so that the rate does not sag to the loop's tick;
        # after a stall (or a clock step) the schedule restarts from now instead of bursting.
        next_s = self._next_ping_s
        if next_s is None or abs(now_local - next_s) >= self.period_s:
            next_s = now_local
        self._next_ping_s = next_s + self.period_s
        self._last_ping_s = now_local
        return PingRequest(sender_id=self.sender_id, sequence=sequence, t1=now_local)

    def on_pong(self, pong: PongReply, now_local: float) -> bool:
        """Records a pong received at local time now_local [s] (its t4).

        Pongs to other pingers, from this replica itself, from a responder other than the tracked
        one, or for a sequence not outstanding (unknown, forgotten or already answered) are ignored.

        Returns:
            True if the pong answered an outstanding ping and the estimator kept its sample.
        """
        if pong.requester_id != self.sender_id or pong.sender_id == self.sender_id:
            return False
        if self._peer_fixed and pong.sender_id != self._responder_id:
            return False
        t1 = self._outstanding.get(pong.sequence)
        if t1 is None:
            return False
        if self._responder_id is not None and pong.sender_id != self._responder_id:
            if self.peer_online(now_local):
                return False
            self.estimator.reset()
        del self._outstanding[pong.sequence]
        self._responder_id = pong.sender_id
        self._last_heard_s = now_local
        # Our own record of t1 is exact; the pong's copy went through the microsecond wire format.
        return self.estimator.add_sample(t1, pong.t2, pong.t3, now_local)

    def peer_online(self, now_local: float, timeout_s: float = PEER_TIMEOUT_S) -> bool:
        """Whether the responder was heard less than timeout_s [s] before now_local [s]."""
        return self._last_heard_s is not None and now_local - self._last_heard_s < timeout_s


class ClockPonger:
    """Answers pings with the responder's receive and send stamps.

    Args:
        responder_id: this replica's random 64-bit id [-].
    """

    def __init__(self, responder_id: int) -> None:
        self.responder_id = responder_id

    def reply(self, ping: PingRequest, t2: float, t3: float) -> PongReply | None:
        """The pong for a ping received at t2 and answered at t3 (responder's clock) [s].

        Returns:
            The pong, or None for this replica's own ping (LCM delivers a process's own messages
            back to it, and a replica's offset to itself is no use).

        Raises:
            ValueError: if t2 or t3 is not finite or t3 < t2.
        """
        if ping.sender_id == self.responder_id:
            return None
        if not (math.isfinite(t2) and math.isfinite(t3) and t3 >= t2):
            raise ValueError(f"pong stamps need finite t2 <= t3, got t2={t2!r}, t3={t3!r}")
        return PongReply(
            sender_id=self.responder_id,
            requester_id=ping.sender_id,
            sequence=ping.sequence,
            t1=ping.t1,
            t2=t2,
            t3=t3,
        )
