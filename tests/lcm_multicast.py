"""Loopback LCM multicast for the tests that run real processes: a URL, or a skip saying why not."""

from __future__ import annotations

import lcm
import pytest


def multicast_url(port: int, group: str = "239.255.76.67") -> str:
    """A host-only multicast URL on ``port``; skips the test where multicast is not available."""
    url = f"udpm://{group}:{port}?ttl=0&recv_buf_size=4194304"
    try:
        lcm.LCM(url)
    except RuntimeError as error:
        pytest.skip(
            f"no LCM multicast here ({error}); bin/test runs the suite in a private network "
            "namespace with a route for 239.0.0.0/8"
        )
    return url
