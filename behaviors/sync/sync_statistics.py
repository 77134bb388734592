"""Counts of what a replica received: applied, dropped (with reasons), lost, reordered."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field


@dataclass
class PeerRecord:
    """What a replica knows of one peer.

    Attributes:
        role: robot or operator (as the peer says).
        last_update_number: the highest update number seen from it.
        last_heard_s: local time of its last message [s].
    """

    role: int
    last_update_number: int
    last_heard_s: float


@dataclass
class SyncStatistics:
    """Replication health of one replica, for logs, plots and tests.

    Attributes:
        received: messages handed to the replica.
        applied: messages merged.
        rejected: reason -> count of messages dropped whole.
        lost: update numbers skipped by peers (messages that never arrived).
        out_of_order: messages that arrived after a newer one from the same peer (or twice).
        last_rejection: the latest rejection, with its detail.
        peers: sender id -> what is known of it.
    """

    received: int = 0
    applied: int = 0
    rejected: Counter[str] = field(default_factory=Counter)
    lost: int = 0
    out_of_order: int = 0
    last_rejection: str = ""
    peers: dict[int, PeerRecord] = field(default_factory=dict)

    def reject(self, reason: str, detail: str) -> None:
        """Count a dropped message."""
        self.rejected[reason] += 1
        self.last_rejection = f"{reason}: {detail}"

    def heard(self, sender_id: int, role: int, update_number: int, now_s: float) -> None:
        """Count drops and reordering from update numbers."""
        peer = self.peers.get(sender_id)
        if peer is None:
            self.peers[sender_id] = PeerRecord(role, update_number, now_s)
            return
        if update_number > peer.last_update_number:
            self.lost += update_number - peer.last_update_number - 1
            peer.last_update_number = update_number
        else:
            self.out_of_order += 1
        peer.last_heard_s = now_s

    def online(self, now_s: float, timeout_s: float = 1.0) -> list[int]:
        """Peers heard within ``timeout_s``."""
        return [
            peer_id
            for peer_id, peer in self.peers.items()
            if now_s - peer.last_heard_s <= timeout_s
        ]
