"""One simulated process of a replication schedule: a replica, its clock and its restarts."""

from __future__ import annotations

import random
from dataclasses import dataclass, field

from behaviors.fields.replica_role import ReplicaRole
from behaviors.sync import tree_message_codec as codec
from behaviors.sync.battery.simulated_network import SimulatedNetwork
from behaviors.sync.sync_tick import SyncTick
from behaviors.sync.tree_replica import TreeReplica

TICK_S = 1.0 / 30.0
HOUR_S = 3600.0


@dataclass
class BatteryHost:
    """One process: a replica with its own clock (offset and rate against simulation time).

    Attributes:
        name: the process, e.g. ``op2``.
        role: robot or operator.
        rng: the host's own random source (its edits, restarts, clock).
        offset_s: its clock at simulation tick 0 [s].
        rate: its clock's rate against simulation time.
        replica: the running replica; None before it joins.
        incarnation: starts so far (a restart is a new process with a new replica id).
        in_tree: node ids its tree held after its last tick.
        steps_requested: manual steps this incarnation requested.
        resets_requested: failure resets this incarnation requested.
        tick: the simulation tick, which stamps what it sends.
    """

    name: str
    role: ReplicaRole
    rng: random.Random
    offset_s: float = 0.0
    rate: float = 1.0
    replica: TreeReplica | None = None
    syncer: SyncTick | None = None
    incarnation: int = 0
    in_tree: set[int] = field(default_factory=set)
    steps_requested: int = 0
    resets_requested: int = 0
    tick: int = 0

    @property
    def key(self) -> str:
        """The network address of this incarnation."""
        return f"{self.name}#{self.incarnation}"

    def clock_s(self, tick: int) -> float:
        """This host's clock at a simulation tick [s]."""
        return self.offset_s + self.rate * tick * TICK_S

    def start(self, network: SimulatedNetwork, tick: int, max_skew_s: float) -> None:
        """A new process: new replica id, new clock (offset within +-``max_skew_s``, rate
        0.5..1.5)."""
        self.incarnation += 1
        self.offset_s = self.rng.uniform(-max_skew_s, max_skew_s)
        self.rate = self.rng.uniform(0.5, 1.5)
        replica = TreeReplica(self.role, self.rng.getrandbits(63) or 1, self.clock_s(tick))
        self.replica = replica
        self.in_tree = set()
        self.steps_requested = self.resets_requested = 0
        network.detach(self.key)
        network.attach(self.key)
        self.syncer = SyncTick(
            replica, lambda snapshot: network.send(self.key, codec.encode(snapshot), self.tick)
        )
