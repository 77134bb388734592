"""A simulated multicast network for replication schedules: loss, duplication, delay, reorder."""

from __future__ import annotations

import random
from collections.abc import Callable
from typing import Generic, TypeVar

T = TypeVar("T")


class Publication(Generic[T]):
    """One publication's bytes, decoded at most once however many receivers it reaches.

    Receivers treat what they receive as read-only (a replica copies what it keeps from a
    snapshot), so one decode serves them all, as one decode per receiver would.
    """

    __slots__ = ("data", "_decode", "_decoded", "_error")

    def __init__(self, data: bytes, decode: Callable[[bytes], T]) -> None:
        self.data = data
        self._decode = decode
        self._decoded: T | None = None
        self._error: Exception | None = None

    def decoded(self) -> T:
        """The decoded message; raises what the decoder raised, every time it is asked."""
        if self._error is not None:
            raise self._error
        if self._decoded is None:
            try:
                self._decoded = self._decode(self.data)
            except Exception as error:
                self._error = error
                raise
        return self._decoded


class SimulatedNetwork(Generic[T]):
    """Per-receiver queues with random loss, duplication, delay (0..max_delay ticks) and
    reordering within a tick.

    Messages travel as bytes and are decoded on delivery. Like multicast, a publication loops
    back to its sender now and then (``echo``).

    Args:
        rng: the network's own random source.
        max_delay: the longest delay of one delivery [ticks].
        decode: turns bytes into a message; it may raise for bad bytes.

    Attributes:
        loss: probability that one delivery is dropped.
        duplication: probability that one delivery arrives twice.
        echo: probability that a sender receives its own publication.
        sent: publications so far.
    """

    def __init__(self, rng: random.Random, max_delay: int, decode: Callable[[bytes], T]) -> None:
        if max_delay < 0:
            raise ValueError(f"max_delay must be >= 0 ticks, not {max_delay}")
        self.rng = rng
        self.max_delay = max_delay
        self.decode = decode
        self.loss = 0.0
        self.duplication = 0.0
        self.echo = 0.1
        self.sent = 0
        self._queues: dict[str, list[tuple[int, float, Publication[T]]]] = {}

    def attach(self, name: str) -> None:
        """A receiver joins, with an empty queue."""
        self._queues[name] = []

    def detach(self, name: str) -> None:
        """A receiver leaves; what was queued for it is gone."""
        self._queues.pop(name, None)

    def send(self, sender: str, data: bytes, tick: int) -> None:
        """Publish ``data`` at ``tick`` to every attached receiver."""
        self.sent += 1
        rng = self.rng
        publication = Publication(data, self.decode)
        for receiver, queue in self._queues.items():
            if receiver == sender and rng.random() >= self.echo:
                continue
            if rng.random() < self.loss:
                continue
            copies = 2 if rng.random() < self.duplication else 1
            for _ in range(copies):
                queue.append((tick + rng.randint(0, self.max_delay), rng.random(), publication))

    def due(self, receiver: str, tick: int) -> list[Publication[T]]:
        """What reaches ``receiver`` by ``tick``, in random order (reordering)."""
        queue = self._queues.get(receiver, [])
        ready = [entry for entry in queue if entry[0] <= tick]
        if not ready:
            return []
        self._queues[receiver] = [entry for entry in queue if entry[0] > tick]
        ready.sort(key=lambda entry: entry[1])
        return [entry[2] for entry in ready]

    def in_flight(self) -> int:
        """Deliveries queued and not yet due."""
        return sum(len(queue) for queue in self._queues.values())
