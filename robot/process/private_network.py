"""Re-running a command inside a private network namespace, so its loopback multicast stays there.

The robot's processes talk LCM over UDP multicast with ``ttl=0``. Harnesses that start a
whole stack (``bin/scenario --isolated``, ``bin/demo``'s door traversal) run it inside a fresh
network namespace with only loopback up and a route for 239.0.0.0/8, so no packet leaves the
namespace and no other run on the host hears it.
"""

from __future__ import annotations

import os
import shutil
import subprocess

NETNS_MARKER = "HUMANOID_IN_NETNS"
"""Set inside the namespace (``bin/test`` sets it too), so a command there does not unshare
again."""
_SCRIPT = 'ip link set lo up && ip route add 239.0.0.0/8 dev lo && exec "$@"'


def in_private_network() -> bool:
    """Whether this process already runs inside such a namespace."""
    return bool(os.environ.get(NETNS_MARKER))


def why_no_private_network() -> str | None:
    """Why no such namespace can be made here, or None when one can (it tries one)."""
    if shutil.which("unshare") is None:
        return "no unshare (util-linux) here to make a private network namespace"
    probe = subprocess.run(
        ["unshare", "--net", "--map-root-user", "true"], capture_output=True, text=True
    )
    if probe.returncode != 0:
        reason = probe.stderr.strip() or f"exit status {probe.returncode}"
        return f"this host allows no private network namespace ({reason})"
    return None


def private_network_command(command: list[str]) -> list[str]:
    """``command`` run inside a new user and network namespace with loopback multicast."""
    return [
        "unshare",
        "--net",
        "--map-root-user",
        "env",
        f"{NETNS_MARKER}=1",
        "bash",
        "-c",
        _SCRIPT,
        "bash",
        *command,
    ]
