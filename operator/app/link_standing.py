"""Whether the robot takes this operator's input: keyed or not, refused and why, accepted."""

from __future__ import annotations

from typing import NamedTuple

from operator_ui.client.behavior_client import BehaviorClient


class LinkStanding(NamedTuple):
    """This operator as the robot's operator link bridge sees it.

    Attributes:
        keyed: whether this app signs what it sends (it has the operator key).
        refused: the bridge's refusals of this operator, ``reason (count)`` each, newest first.
        detail: the newest refusal's detail, as the bridge wrote it.
        accepted: whether the bridge has accepted a message from this operator.
        heard_bridge: whether an OPERATOR_LINK_STATUS arrived at all.
    """

    keyed: bool
    refused: tuple[str, ...]
    detail: str
    accepted: bool
    heard_bridge: bool

    @property
    def ok(self) -> bool:
        """Nothing to warn about: keyed and not refused."""
        return self.keyed and not self.refused

    def text(self) -> str:
        """One line for the menu bar; empty when keyed, accepted or not yet judged, unrefused."""
        parts = []
        if not self.keyed:
            parts.append("UNKEYED: edits are sent unsigned")
        if self.refused:
            reasons = ", ".join(dict.fromkeys(r.split(" ", 1)[0] for r in self.refused))
            parts.append(f"REFUSED by robot: {reasons}")
        return " | ".join(parts)

    def as_json(self) -> dict[str, object]:
        """For ``state.json``."""
        return self._asdict() | {"refused": list(self.refused), "text": self.text()}


def link_standing(client: BehaviorClient) -> LinkStanding:
    """Where an operator client stands with the robot's bridge."""
    link = client.link
    refusals = link.refusals()
    return LinkStanding(
        keyed=link.signer is not None,
        refused=tuple(f"{r.reason} ({r.count} {r.channel})" for r in refusals),
        detail=refusals[0].last_detail if refusals else "",
        accepted=link.accepted_by_robot(),
        heard_bridge=link.link_status is not None,
    )
