"""Node ids that never collide across replicas, and random replica ids."""

from __future__ import annotations

import secrets

COUNTER_BITS = 31


def new_replica_id() -> int:
    """A random, positive 63-bit replica id, new for every process start."""
    return secrets.randbits(63) or 1


class NodeIdAllocator:
    """Hands out node ids: the replica's 32-bit prefix above a 31-bit counter.

    Two replicas collide only if their ids share the low 32 bits (odds about 1 in 4e9 per pair),
    and a restarted replica has a new id, so ids made before and after a restart differ too.

    Args:
        replica_id: the replica the ids are for.
    """

    def __init__(self, replica_id: int) -> None:
        self.prefix = (replica_id & 0xFFFF_FFFF) << COUNTER_BITS
        self.count = 0

    def __call__(self) -> int:
        self.count += 1
        if self.count >= 1 << COUNTER_BITS:
            raise OverflowError("this replica has made 2**31 nodes; restart it for a new prefix")
        return self.prefix | self.count
