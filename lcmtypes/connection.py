"""Opening the LCM handle every process uses, with an error that says how to fix it."""

from __future__ import annotations

import os

import lcm

from lcmtypes.channels import DEFAULT_LCM_URL, DEFAULT_OPERATOR_LINK_URL

OPERATOR_LINK_URL_VARIABLE = "HUMANOID_OPERATOR_LINK_URL"


class LcmUnavailableError(RuntimeError):
    """LCM could not be opened at the configured URL."""


def lcm_url() -> str:
    """The LCM URL: ``LCM_DEFAULT_URL`` (LCM's own variable), else loopback-only multicast."""
    return os.environ.get("LCM_DEFAULT_URL", DEFAULT_LCM_URL)


def operator_link_url() -> str:
    """The operator link's URL: ``HUMANOID_OPERATOR_LINK_URL``, else loopback-only multicast."""
    return os.environ.get(OPERATOR_LINK_URL_VARIABLE, DEFAULT_OPERATOR_LINK_URL)


def open_lcm(url: str | None = None) -> lcm.LCM:
    """An ``lcm.LCM`` for ``url`` (default ``lcm_url()``); raises LcmUnavailableError."""
    url = url or lcm_url()
    try:
        return lcm.LCM(url)
    except RuntimeError as error:
        hint = (
            " (multicast needs a route: ip route add 239.0.0.0/8 dev lo)"
            if url.startswith("udpm")
            else ""
        )
        raise LcmUnavailableError(f"cannot open LCM at {url}: {error}{hint}") from None
