"""The operator link's security, shared by the robot's bridge and every operator: keys, signing,
verification and per-sender limits."""

from __future__ import annotations

from behaviors.link.message_signer import MessageSigner, mac_of
from behaviors.link.operator_key import (
    KEY_VARIABLE,
    OperatorKeyError,
    default_key_path,
    key_id,
    load_key,
    new_key,
    parse_key,
    write_key,
)
from behaviors.link.sender_limits import SenderLimits
from behaviors.link.signature_verifier import SignatureVerifier

__all__ = [
    "KEY_VARIABLE",
    "MessageSigner",
    "OperatorKeyError",
    "SenderLimits",
    "SignatureVerifier",
    "default_key_path",
    "key_id",
    "load_key",
    "mac_of",
    "new_key",
    "parse_key",
    "write_key",
]
