"""The LCM edge of a replica: tree snapshots and the clock exchange in and out."""

from __future__ import annotations

import logging
from collections.abc import Callable
from typing import Any

from behaviors.fields.replica_role import ReplicaRole
from behaviors.sync import scene_message_codec, tree_message_codec
from behaviors.sync.clock_exchange import ClockPinger, ClockPonger, PingRequest, PongReply
from behaviors.sync.scene_replica import SceneReplica
from behaviors.sync.scene_snapshot import SceneSnapshot
from behaviors.sync.sync_message_error import SyncMessageError
from behaviors.sync.tree_replica import TreeReplica
from behaviors.sync.tree_snapshot import TreeSnapshot
from lcmtypes import channels, clock_ping_t, clock_pong_t

LOG = logging.getLogger(__name__)
US = 1e6


class ReplicaLink:
    """Owns a replica's traffic on an LCM handle it is given (``lcm.LCM`` or a look-alike).

    Received tree messages are decoded here; a bad one is counted in the replica's statistics
    and logged (at most once per reason per second), never applied. The robot answers clock
    pings with its robot time; an operator pings the robot and maps its own clock onto robot
    time with the offset estimate.

    Args:
        lc: the LCM handle (subscribe, publish, handle_timeout).
        replica: the replica this link serves.
        clock: this side's clock for the exchange: robot time on the robot, the local monotonic
            clock on an operator [s].
    """

    def __init__(
        self,
        lc: Any,
        replica: TreeReplica,
        clock: Callable[[], float],
        scene: SceneReplica | None = None,
    ) -> None:
        self.lc = lc
        self.replica = replica
        self.scene = scene
        self.clock = clock
        self.snapshot_listeners: list[Callable[[TreeSnapshot], None]] = []
        self._last_logged: dict[str, float] = {}
        self._subscriptions = [lc.subscribe(channels.BEHAVIOR_TREE, self._on_tree)]
        if scene is not None:
            self._subscriptions.append(lc.subscribe(channels.BEHAVIOR_SCENE, self._on_scene))
        self.pinger: ClockPinger | None = None
        self.ponger: ClockPonger | None = None
        if replica.role is ReplicaRole.ROBOT:
            self.ponger = ClockPonger(replica.id)
            self._subscriptions.append(lc.subscribe(channels.CLOCK_PING, self._on_ping))
        else:
            self.pinger = ClockPinger(replica.id)
            self._subscriptions.append(lc.subscribe(channels.CLOCK_PONG, self._on_pong))

    def close(self) -> None:
        """Stop receiving."""
        for subscription in self._subscriptions:
            self.lc.unsubscribe(subscription)
        self._subscriptions = []

    def agreed_now(self, local_now_s: float) -> float:
        """The agreed (robot) time at a local time; the local time until an estimate exists."""
        if self.pinger is None or self.pinger.estimator.sample_count == 0:
            return local_now_s
        return self.pinger.estimator.to_peer(local_now_s)

    def publish(self, snapshot: TreeSnapshot) -> None:
        """Send a snapshot on BEHAVIOR_TREE."""
        self.lc.publish(channels.BEHAVIOR_TREE, tree_message_codec.encode(snapshot))

    def publish_scene(self, snapshot: SceneSnapshot) -> None:
        """Send a scene snapshot on BEHAVIOR_SCENE."""
        self.lc.publish(channels.BEHAVIOR_SCENE, scene_message_codec.encode(snapshot))

    def ping_if_due(self) -> None:
        """Operator: send a clock ping when its period has passed."""
        now_s = self.clock()
        if self.pinger is not None and self.pinger.due(now_s):
            ping = self.pinger.make_ping(now_s)
            message = clock_ping_t()
            message.sender_id, message.sequence = ping.sender_id, ping.sequence
            message.utime = message.t1 = round(ping.t1 * US)
            self.lc.publish(channels.CLOCK_PING, message.encode())

    def _on_tree(self, channel: str, data: bytes) -> None:
        try:
            snapshot = tree_message_codec.decode(data)
        except SyncMessageError as error:
            self.replica.reject(error)
            self._log_rejection(error)
            return
        self.replica.receive(snapshot)
        for listener in self.snapshot_listeners:
            listener(snapshot)

    def _on_scene(self, channel: str, data: bytes) -> None:
        assert self.scene is not None
        try:
            snapshot = scene_message_codec.decode(data)
        except SyncMessageError as error:
            self.scene.reject(error)
            self._log_rejection(error, channel)
            return
        self.scene.receive(snapshot)

    def _log_rejection(
        self, error: SyncMessageError, channel: str = channels.BEHAVIOR_TREE
    ) -> None:
        now_s = self.clock()
        key = f"{channel} {error.reason}"
        if now_s - self._last_logged.get(key, -1e9) >= 1.0:
            self._last_logged[key] = now_s
            LOG.warning("dropped a %s message: %s", channel, error)

    def _on_ping(self, channel: str, data: bytes) -> None:
        t2 = self.clock()
        assert self.ponger is not None
        try:
            message = clock_ping_t.decode(data)
            ping = PingRequest(message.sender_id, message.sequence, message.t1 / US)
            pong = self.ponger.reply(ping, t2, max(t2, self.clock()))
        except ValueError as error:
            LOG.warning("dropped a %s message: %s", channels.CLOCK_PING, error)
            return
        if pong is None:
            return
        reply = clock_pong_t()
        reply.sender_id, reply.requester_id, reply.sequence = (
            pong.sender_id,
            pong.requester_id,
            pong.sequence,
        )
        reply.t1, reply.t2 = round(pong.t1 * US), round(pong.t2 * US)
        reply.utime = reply.t3 = round(pong.t3 * US)
        self.lc.publish(channels.CLOCK_PONG, reply.encode())

    def _on_pong(self, channel: str, data: bytes) -> None:
        t4 = self.clock()
        assert self.pinger is not None
        try:
            message = clock_pong_t.decode(data)
        except ValueError as error:
            LOG.warning("dropped a %s message: %s", channels.CLOCK_PONG, error)
            return
        pong = PongReply(
            message.sender_id,
            message.requester_id,
            message.sequence,
            message.t1 / US,
            message.t2 / US,
            message.t3 / US,
        )
        self.pinger.on_pong(pong, t4)
