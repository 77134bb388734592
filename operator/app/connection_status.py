"""The connection to the robot as the menu bar shows it: robot id, clock offset, message age."""

from __future__ import annotations

import math
from typing import NamedTuple

from operator_ui.client.behavior_client import BehaviorClient

from behaviors.fields.replica_role import ReplicaRole
from behaviors.sync.tree_replica import PEER_TIMEOUT_S


class ConnectionStatus(NamedTuple):
    """Where the operator stands with the robot.

    Attributes:
        state: ``waiting for robot``, ``syncing``, ``connected`` or ``robot lost``.
        robot_id: the followed robot's replica id, 0 before one is heard.
        clock_offset_s: robot clock minus local clock [s] (0 before a pong).
        clock_error_bound_s: bound on that offset's error [s] (inf before a pong).
        last_message_age_s: since the robot's latest tree message [s] (inf before one).
        operators: other operator replicas heard within a second.
        messages_lost: update numbers skipped by peers, as counted by the replica.
        messages_rejected: tree messages dropped as malformed.
    """

    state: str
    robot_id: int
    clock_offset_s: float
    clock_error_bound_s: float
    last_message_age_s: float
    operators: int
    messages_lost: int
    messages_rejected: int

    def text(self) -> str:
        """One line for the menu bar."""
        if self.robot_id == 0:
            return "waiting for robot"
        offset = (
            f"offset {self.clock_offset_s * 1e3:+.1f} ± {self.clock_error_bound_s * 1e3:.1f} ms"
            if math.isfinite(self.clock_error_bound_s)
            else "offset unknown"
        )
        age = (
            f"{self.last_message_age_s:.1f} s ago"
            if math.isfinite(self.last_message_age_s)
            else "never"
        )
        return f"{self.state}: robot {self.robot_id:016x} | {offset} | last message {age}"

    def as_json(self) -> dict[str, object]:
        """For ``state.json`` (infinities as None)."""
        return {
            name: (None if isinstance(value, float) and not math.isfinite(value) else value)
            for name, value in self._asdict().items()
        } | {"text": self.text()}


def connection_status(client: BehaviorClient, local_now_s: float) -> ConnectionStatus:
    """The status of an operator client at a local time [s]."""
    replica = client.replica
    statistics = replica.statistics
    robot_id = replica.robot_id or 0
    robot = statistics.peers.get(robot_id) if robot_id else None
    age_s = local_now_s - robot.last_heard_s if robot is not None else math.inf
    pinger = client.link.pinger
    offset_s, bound_s = 0.0, math.inf
    if pinger is not None and pinger.estimator.sample_count:
        estimate = pinger.estimator.estimate(local_now_s)
        offset_s, bound_s = estimate.offset_s, estimate.error_bound_s
    if robot is None:
        state = "waiting for robot"
    elif age_s > PEER_TIMEOUT_S:
        state = "robot lost"
    elif not client.synced():
        state = "syncing"
    else:
        state = "connected"
    operators = sum(
        1
        for peer_id in statistics.online(local_now_s)
        if statistics.peers[peer_id].role == int(ReplicaRole.OPERATOR)
    )
    return ConnectionStatus(
        state,
        robot_id,
        offset_s,
        bound_s,
        age_s,
        operators,
        statistics.lost,
        sum(statistics.rejected.values()),
    )
