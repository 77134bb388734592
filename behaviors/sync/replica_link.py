"""The LCM edge of a replica: tree snapshots and the clock exchange in and out."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from behaviors.fields.replica_role import ReplicaRole
from behaviors.link.message_signer import MessageSigner
from behaviors.sync import scene_message_codec, tree_message_codec
from behaviors.sync.clock_exchange import ClockPinger, ClockPonger, PingRequest, PongReply
from behaviors.sync.scene_replica import SceneReplica
from behaviors.sync.scene_snapshot import SceneSnapshot
from behaviors.sync.sync_message_error import SyncMessageError
from behaviors.sync.tree_replica import TreeReplica
from behaviors.sync.tree_snapshot import TreeSnapshot
from lcmtypes import channels, clock_ping_t, clock_pong_t, link_refusal_t
from lcmtypes.guarded_edge import GuardedEdge
from lcmtypes.message_checks import MessageRefused

US = 1e6
REPLICATION_QUEUE_MESSAGES = 300
"""Tree and scene messages LCM holds for a replica that falls behind (10 s of one peer at 30 Hz)."""


class ReplicaLink:
    """Owns a replica's traffic on an LCM handle it is given (``lcm.LCM`` or a look-alike).

    Everything received goes through the process's guarded edge; a bad tree or scene message is
    also counted in the replica's statistics by reason, never applied. The robot answers clock
    pings with its robot time; an operator pings the robot and maps its own clock onto robot
    time with the offset estimate.

    On the operator link an operator signs everything it sends (``signer``): its tree, scene
    and pings go out as ``signed_message_t`` on ``SIGNED_<CHANNEL>``, which the robot's bridge
    verifies; ``send`` does the same for any other message (AI2R commands, footsteps). It also
    listens to the bridge's OPERATOR_LINK_STATUS: ``refusals()`` says plainly when and why the
    robot refuses this operator (unsigned, wrong key, ...).

    Args:
        lc: the process's guarded edge, or an LCM handle (``lcm.LCM`` or a look-alike), which
            then gets an edge of its own (``edge``).
        replica: the replica this link serves.
        clock: see above.
        scene: the scene replica, when the side has one.
        signer: an operator's signer for the operator link; None sends plain messages (the
            robot, and operators on the robot's own network).
        clock: this side's clock for the exchange: robot time on the robot, the local monotonic
            clock on an operator [s].
    """

    def __init__(
        self,
        lc: Any,
        replica: TreeReplica,
        clock: Callable[[], float],
        scene: SceneReplica | None = None,
        signer: MessageSigner | None = None,
    ) -> None:
        self.edge = GuardedEdge.of(lc)
        self.signer = signer
        self.link_status: Any = None
        self.lc = self.edge.lc
        self.replica = replica
        self.scene = scene
        self.clock = clock
        self.snapshot_listeners: list[Callable[[TreeSnapshot], None]] = []
        self.bytes_received = 0  # tree and scene messages, as they came (own ones heard back too)
        self.bytes_sent = 0  # tree and scene messages, before any signing
        edge = self.edge
        self._subscriptions = [
            edge.subscribe(channels.BEHAVIOR_TREE, self._on_tree, decode=self._decode_tree)
        ]
        if scene is not None:
            self._subscriptions.append(
                edge.subscribe(channels.BEHAVIOR_SCENE, self._on_scene, decode=self._decode_scene)
            )
        for subscription in self._subscriptions:
            # LCM keeps 30 unhandled messages per subscription and drops newer ones: a replica
            # left a second behind by a loaded host would lose deltas until the next keyframe
            subscription.set_queue_capacity(REPLICATION_QUEUE_MESSAGES)
        self.pinger: ClockPinger | None = None
        self.ponger: ClockPonger | None = None
        if replica.role is ReplicaRole.ROBOT:
            self.ponger = ClockPonger(replica.id)
            self._subscriptions.append(edge.subscribe(channels.CLOCK_PING, self._on_ping))
        else:
            self.pinger = ClockPinger(replica.id)
            self._subscriptions.append(edge.subscribe(channels.CLOCK_PONG, self._on_pong))
            self._subscriptions.append(
                edge.subscribe(channels.OPERATOR_LINK_STATUS, self._on_link_status)
            )

    def close(self) -> None:
        """Stop receiving."""
        for subscription in self._subscriptions:
            self.edge.unsubscribe(subscription)
        self._subscriptions = []

    def agreed_now(self, local_now_s: float) -> float:
        """The agreed (robot) time at a local time; the local time until an estimate exists."""
        if self.pinger is None or self.pinger.estimator.sample_count == 0:
            return local_now_s
        return self.pinger.estimator.to_peer(local_now_s)

    def send(self, channel: str, message: Any) -> None:
        """Publish a message (or its bytes) for the robot: signed when this link has a signer."""
        if self.signer is not None:
            self.signer.publish(self.edge, channel, message)
        else:
            self.edge.publish(channel, message)

    def publish(self, snapshot: TreeSnapshot) -> None:
        """Send a snapshot on BEHAVIOR_TREE."""
        data = tree_message_codec.encode(snapshot)
        self.bytes_sent += len(data)
        self.send(channels.BEHAVIOR_TREE, data)

    def publish_scene(self, snapshot: SceneSnapshot) -> None:
        """Send a scene snapshot on BEHAVIOR_SCENE."""
        data = scene_message_codec.encode(snapshot)
        self.bytes_sent += len(data)
        self.send(channels.BEHAVIOR_SCENE, data)

    def refusals(self) -> list[link_refusal_t]:
        """What the robot's bridge last said it refused from this operator (empty: nothing)."""
        if self.link_status is None:
            return []
        return [r for r in self.link_status.refusals if r.sender_id == self.replica.id]

    def accepted_by_robot(self) -> bool:
        """Whether the robot's bridge has accepted a message from this operator."""
        status = self.link_status
        return status is not None and self.replica.id in status.accepted_senders

    def _on_link_status(self, channel: str, status: Any) -> None:
        self.link_status = status

    def ping_if_due(self) -> None:
        """Operator: send a clock ping when its period has passed."""
        now_s = self.clock()
        if self.pinger is not None and self.pinger.due(now_s):
            ping = self.pinger.make_ping(now_s)
            message = clock_ping_t()
            message.sender_id, message.sequence = ping.sender_id, ping.sequence
            message.utime = message.t1 = round(ping.t1 * US)
            self.send(channels.CLOCK_PING, message)

    def _decode_tree(self, data: bytes) -> TreeSnapshot:
        self.bytes_received += len(data)
        try:
            return tree_message_codec.decode(data)
        except SyncMessageError as error:
            self.replica.reject(error)
            raise

    def _decode_scene(self, data: bytes) -> SceneSnapshot:
        assert self.scene is not None
        self.bytes_received += len(data)
        try:
            return scene_message_codec.decode(data)
        except SyncMessageError as error:
            self.scene.reject(error)
            raise

    def _refuse_plain_operator(self, channel: str, role: ReplicaRole, sender_id: int) -> None:
        """On the operator link only the robot's bridge sends plain tree and scene messages: a
        keyed operator merges no other operator's plain edits (it would pass them on signed)."""
        if self.signer is not None and role is not ReplicaRole.ROBOT:
            raise MessageRefused(
                "unsigned",
                f"a plain {channel} message from operator {sender_id}: operators on the link "
                "are heard through the robot, which takes signed edits only",
            )

    def _on_tree(self, channel: str, snapshot: TreeSnapshot) -> None:
        self._refuse_plain_operator(channel, snapshot.sender_role, snapshot.sender_id)
        self.replica.receive(snapshot)
        for listener in self.snapshot_listeners:
            listener(snapshot)

    def _on_scene(self, channel: str, snapshot: SceneSnapshot) -> None:
        assert self.scene is not None
        self._refuse_plain_operator(channel, snapshot.sender_role, snapshot.sender_id)
        self.scene.receive(snapshot)

    def _on_ping(self, channel: str, message: Any) -> None:
        t2 = self.clock()
        assert self.ponger is not None
        ping = PingRequest(message.sender_id, message.sequence, message.t1 / US)
        pong = self.ponger.reply(ping, t2, max(t2, self.clock()))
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
        self.edge.publish(channels.CLOCK_PONG, reply)

    def _on_pong(self, channel: str, message: Any) -> None:
        t4 = self.clock()
        assert self.pinger is not None
        pong = PongReply(
            message.sender_id,
            message.requester_id,
            message.sequence,
            message.t1 / US,
            message.t2 / US,
            message.t3 / US,
        )
        self.pinger.on_pong(pong, t4)
