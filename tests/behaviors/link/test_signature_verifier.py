"""Signing and verifying operator messages, and the per-sender limits."""

from __future__ import annotations

import pytest

from behaviors.link.message_signer import MessageSigner
from behaviors.link.sender_limits import SenderLimits
from behaviors.link.signature_verifier import SignatureVerifier
from lcmtypes.message_checks import MessageRefused

KEY = bytes(32)
NOW_S = 1_800_000_000.0


def signer(sender_id: int = 7, key: bytes = KEY, at_s: float = NOW_S) -> MessageSigner:
    return MessageSigner(key, sender_id, wall_clock=lambda: at_s)


def reason(verifier: SignatureVerifier, channel: str, message: object) -> str:
    with pytest.raises(MessageRefused) as caught:
        verifier.verify(channel, message, NOW_S)
    return caught.value.reason


def test_a_signed_message_passes_once() -> None:
    verifier = SignatureVerifier(KEY)
    message = signer().sign("AI2R_COMMAND", b"payload")
    assert verifier.verify("AI2R_COMMAND", message, NOW_S) == b"payload"
    assert reason(verifier, "AI2R_COMMAND", message) == "replayed"


def test_the_signature_covers_channel_payload_sender_sequence_and_time() -> None:
    verifier = SignatureVerifier(KEY)
    assert reason(verifier, "CONTROLLER_FOOTSTEPS", signer().sign("AI2R_COMMAND", b"x")) == (
        "bad-signature"
    )
    for field, value in (("payload", b"y"), ("sender_id", 8), ("sequence", 5), ("utime", 1)):
        message = signer().sign("AI2R_COMMAND", b"x")
        setattr(message, field, value)
        assert reason(verifier, "AI2R_COMMAND", message) == "bad-signature", field


def test_other_keys_old_messages_and_a_robot_without_key_refuse() -> None:
    verifier = SignatureVerifier(KEY)
    assert reason(verifier, "X", signer(key=bytes([1]) * 32).sign("X", b"")) == "wrong-key"
    assert reason(verifier, "X", signer(at_s=NOW_S - 31).sign("X", b"")) == "stale"
    assert reason(SignatureVerifier(None), "X", signer().sign("X", b"")) == "no-key"


def test_sequences_are_per_sender() -> None:
    verifier = SignatureVerifier(KEY)
    first, second = signer(1), signer(2)
    assert verifier.verify("X", first.sign("X", b"a"), NOW_S) == b"a"
    assert verifier.verify("X", second.sign("X", b"b"), NOW_S) == b"b"


def test_sender_limits_refill_with_time_and_cap_message_size() -> None:
    limits = SenderLimits(messages_per_s=10.0, bytes_per_s=1e6, burst_s=1.0, max_message_bytes=100)
    for _ in range(10):
        limits.admit(1, 10, now_s=0.0)
    with pytest.raises(MessageRefused, match="over 10 messages"):
        limits.admit(1, 10, now_s=0.0)
    limits.admit(2, 10, now_s=0.0)  # another sender has its own budget
    limits.admit(1, 10, now_s=0.1)  # a tenth of a second refills one message
    with pytest.raises(MessageRefused) as caught:
        limits.admit(3, 101, now_s=0.0)
    assert caught.value.reason == "too-large"
