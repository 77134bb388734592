"""The one bridge between the robot's network and the operator link, at the behavior side."""

from __future__ import annotations

import hashlib
import time
from collections import OrderedDict, deque
from collections.abc import Callable
from pathlib import Path
from typing import Any

import lcmtypes
from behaviors.link.operator_key import default_key_path, load_key
from behaviors.link.sender_limits import SenderLimits
from behaviors.link.signature_verifier import SignatureVerifier
from lcmtypes import channels, link_refusal_t, operator_link_status_t
from lcmtypes.connection import open_lcm, operator_link_url
from lcmtypes.guarded_edge import GuardedEdge
from lcmtypes.message_checks import MessageRefused
from robot.bridge.point_cloud_thinning import MAX_FORWARDED_POINTS, thin_point_cloud

DEFAULT_STATE_RATE_HZ = 30.0
DEFAULT_CAMERA_RATE_HZ = 5.0
DEFAULT_CLOUD_RATE_HZ = 1.0
STATUS_PERIOD_S = 0.5
# digests of recent forwards, so that the bridge's own messages are not taken for new ones
RECENT_DIGESTS = 512
MAX_REPORTED_REFUSALS = 32
# inbound channels whose messages carry the sender's replica id, to name who was refused
_WITH_SENDER_ID = frozenset({channels.BEHAVIOR_TREE, channels.BEHAVIOR_SCENE, channels.CLOCK_PING})


class OperatorBridge:
    """Forwards what operators need out to the operator link, and signed operator input in.

    Outbound (robot network -> link): ``channels.OPERATOR_OUTBOUND``, robot state, camera
    color and the point cloud rate-limited, the cloud cut to at most ``max_cloud_points``
    (``thin_point_cloud``; a cloud that is not whole is refused as ``bad-cloud``). Inbound (link -> robot network): only ``signed_message_t`` on
    ``SIGNED_<CHANNEL>`` for ``channels.OPERATOR_INBOUND``, verified (``SignatureVerifier``) and
    within the sender's limits (``SenderLimits``); its inner message must be of the channel's type.
    Plain messages on the link's inbound channels are counted as ``unsigned``. Every refusal is
    counted on the link edge by channel and reason, and per sender in OPERATOR_LINK_STATUS (2 Hz)
    so an operator sees that it is refused and why.

    Args:
        internal: the guarded edge on the robot's own network.
        link: the guarded edge on the operator link.
        verifier: checks signatures (the robot's key).
        limits: per-sender rate and size limits.
        state_rate_hz: the most robot states forwarded per second [Hz].
        camera_rate_hz: the most camera images forwarded per second [Hz].
        cloud_rate_hz: the most point clouds forwarded per second [Hz].
        max_cloud_points: the most points of a forwarded cloud [-].
        wall_clock: seconds since the epoch, for the freshness of signatures.
        monotonic: paces the rate-limited streams and the status [s].
    """

    def __init__(
        self,
        internal: GuardedEdge,
        link: GuardedEdge,
        verifier: SignatureVerifier,
        limits: SenderLimits | None = None,
        state_rate_hz: float = DEFAULT_STATE_RATE_HZ,
        camera_rate_hz: float = DEFAULT_CAMERA_RATE_HZ,
        cloud_rate_hz: float = DEFAULT_CLOUD_RATE_HZ,
        max_cloud_points: int = MAX_FORWARDED_POINTS,
        wall_clock: Callable[[], float] = time.time,
        monotonic: Callable[[], float] = time.monotonic,
    ) -> None:
        self.internal = internal
        self.link = link
        self.verifier = verifier
        self.limits = limits or SenderLimits()
        self._wall_clock = wall_clock
        self._monotonic = monotonic
        self._periods_s = {
            channels.ROBOT_STATE: 1.0 / state_rate_hz,
            channels.CAMERA_COLOR: 1.0 / camera_rate_hz,
            channels.POINT_CLOUD: 1.0 / cloud_rate_hz,
        }
        self.max_cloud_points = max_cloud_points
        self._last_forward_s: dict[str, float] = {}
        self._sent_out = _RecentDigests()
        self._brought_in = _RecentDigests()
        self._own = _RecentDigests()
        self.forwarded_in = 0
        self.forwarded_out = 0
        self.accepted_senders: OrderedDict[int, None] = OrderedDict()
        self.refusals: OrderedDict[tuple[int, str, str], list[Any]] = OrderedDict()
        self._next_status_s = monotonic()
        for channel in channels.OPERATOR_OUTBOUND:
            internal.subscribe(channel, self._outbound, decode=_fingerprinted(channel))
        for channel in channels.OPERATOR_INBOUND:
            link.subscribe(channels.signed(channel), self._inbound)
            link.subscribe(channel, self._unsigned, decode=_fingerprinted(channel))

    @classmethod
    def on_link(cls, internal: GuardedEdge, link_lc: Any, key: bytes) -> OperatorBridge:
        """A bridge from the robot's edge to an operator link handle, verifying with ``key``.

        The link's edge counts its refusals with the robot's edge (``link/`` in front), so
        the process's heartbeat reports both.
        """
        link = GuardedEdge(link_lc, rejections=internal.rejections, label="link/")
        return cls(internal, link, SignatureVerifier(key))

    @classmethod
    def open(cls, internal: GuardedEdge, key_path: Path | None = None) -> OperatorBridge:
        """The bridge on this environment's operator link (``operator_link_url``), verifying
        with the key in ``key_path`` (default: the per-user key file).

        Raises:
            OperatorKeyError: no usable key there (``bin/operator-key new``).
            LcmUnavailableError: the link's URL does not open.
        """
        key = load_key(key_path or default_key_path())
        return cls.on_link(internal, open_lcm(operator_link_url()), key)

    # -- forwarding ----------------------------------------------------------------------------

    def forward_own(self, channel: str, data: bytes) -> None:
        """Forward a message the behavior process publishes itself (a publish hook of its edge).

        Its copy heard back on the robot's network is then not forwarded again.
        """
        if channel not in channels.OPERATOR_OUTBOUND or data in self._brought_in:
            return
        self._own.add(data)
        self._forward(channel, data)

    def _outbound(self, channel: str, data: bytes) -> None:
        if data in self._brought_in or data in self._own:
            return  # an operator's message brought in, or one forwarded before it came back
        self._forward(channel, data)

    def _forward(self, channel: str, data: bytes) -> None:
        period_s = self._periods_s.get(channel)
        if period_s is not None:
            now_s = self._monotonic()
            if now_s - self._last_forward_s.get(channel, -1e9) < period_s:
                return
            self._last_forward_s[channel] = now_s
        if channel == channels.POINT_CLOUD:
            try:
                data = thin_point_cloud(data, self.max_cloud_points)
            except ValueError as error:
                raise MessageRefused("bad-cloud", str(error)) from None
        self._sent_out.add(data)
        self.link.publish(channel, data)
        self.forwarded_out += 1

    def _inbound(self, signed_channel: str, message: Any) -> None:
        channel = channels.UNSIGNED_CHANNELS[signed_channel]
        try:
            # verified first: an unverified sender id could drain someone else's budget
            payload = self.verifier.verify(channel, message, self._wall_clock())
            self.limits.admit(message.sender_id, message.num_bytes, self._monotonic())
            _check_inner(channel, payload)
        except MessageRefused as refusal:
            self._refuse(message.sender_id, signed_channel, refusal.reason, str(refusal))
            raise
        self.accepted_senders[message.sender_id] = None
        self.accepted_senders.move_to_end(message.sender_id)
        while len(self.accepted_senders) > MAX_REPORTED_REFUSALS:
            self.accepted_senders.popitem(last=False)
        self._brought_in.add(payload)
        self.internal.publish(channel, payload)
        self.forwarded_in += 1

    def _unsigned(self, channel: str, data: bytes) -> None:
        if data in self._sent_out:
            return  # the bridge's own outbound publication, heard back
        sender_id = _sender_of(channel, data)
        detail = f"a plain {channel} message from sender {sender_id}: operators must sign"
        self._refuse(sender_id, channel, "unsigned", detail)
        raise MessageRefused("unsigned", detail)

    def _refuse(self, sender_id: int, channel: str, reason: str, detail: str) -> None:
        key = (sender_id, channel, reason)
        entry = self.refusals.pop(key, None) or [0, ""]
        entry[0] += 1
        entry[1] = detail
        self.refusals[key] = entry
        while len(self.refusals) > MAX_REPORTED_REFUSALS:
            self.refusals.popitem(last=False)

    # -- status --------------------------------------------------------------------------------

    def status_message(self, utime: int) -> operator_link_status_t:
        """The bridge's status: key, forward counts, accepted senders, refusals."""
        status = operator_link_status_t()
        status.utime = utime
        status.key_id = self.verifier.key_id
        status.forwarded_in, status.forwarded_out = self.forwarded_in, self.forwarded_out
        status.accepted_senders = list(self.accepted_senders)
        status.num_senders = len(status.accepted_senders)
        for (sender_id, channel, reason), (count, detail) in reversed(self.refusals.items()):
            refusal = link_refusal_t()
            refusal.sender_id, refusal.channel, refusal.reason = sender_id, channel, reason
            refusal.count, refusal.last_detail = count, detail
            status.refusals.append(refusal)
        status.num_refusals = len(status.refusals)
        return status

    def publish_status_if_due(self, utime: int) -> None:
        """Publish OPERATOR_LINK_STATUS on the link every half second."""
        now_s = self._monotonic()
        if now_s < self._next_status_s:
            return
        self._next_status_s = now_s + STATUS_PERIOD_S
        self.link.publish(channels.OPERATOR_LINK_STATUS, self.status_message(utime))


class _RecentDigests:
    # The digests of the newest RECENT_DIGESTS messages: LCM hands a publisher its own messages
    # back, and the bridge must not take what it forwarded for new traffic.
    def __init__(self) -> None:
        self._order: deque[bytes] = deque(maxlen=RECENT_DIGESTS)
        self._set: set[bytes] = set()

    def add(self, data: bytes) -> None:
        if len(self._order) == self._order.maxlen:
            self._set.discard(self._order[0])
        digest = hashlib.blake2b(data, digest_size=16).digest()
        self._order.append(digest)
        self._set.add(digest)

    def __contains__(self, data: object) -> bool:
        assert isinstance(data, bytes)
        return hashlib.blake2b(data, digest_size=16).digest() in self._set


def _fingerprinted(channel: str) -> Callable[[bytes], bytes]:
    # Forwarded bytes are not decoded (a 2000-node tree at 30 Hz would cost a core), only
    # checked to be the channel's type; the receivers decode them behind their own edges.
    expected = getattr(lcmtypes, channels.CHANNEL_TYPES[channel])._get_packed_fingerprint()

    def decode(data: bytes) -> bytes:
        if bytes(data[:8]) != expected:
            raise MessageRefused("wrong-type", f"not a {channels.CHANNEL_TYPES[channel]}")
        return bytes(data)

    return decode


def _check_inner(channel: str, payload: bytes) -> None:
    message_type = getattr(lcmtypes, channels.CHANNEL_TYPES[channel])
    if payload[:8] != message_type._get_packed_fingerprint():
        raise MessageRefused("wrong-type", f"signed payload is not a {message_type.__name__}")


def _sender_of(channel: str, data: bytes) -> int:
    if channel not in _WITH_SENDER_ID:
        return 0
    try:
        message = lcmtypes.decode(getattr(lcmtypes, channels.CHANNEL_TYPES[channel]), data)
    except lcmtypes.DecodeError:
        return 0
    return int(message.sender_id)
