"""Hostile LCM traffic and ``bin/fuzz-lcm``, which publishes it at a stack."""

from __future__ import annotations

from robot.fuzz.hostile_traffic import KINDS, HostileMessage, HostileTraffic

__all__ = ["KINDS", "HostileMessage", "HostileTraffic"]
