"""A bench's measurement re-run inside a private network namespace, its JSON result read back."""

from __future__ import annotations

import json
import subprocess
import sys

from robot.process.private_network import private_network_command


def result_in_private_network(name: str, script: str, args: list[str]) -> dict[str, object]:
    """Run ``script --json ARGS`` in a new private network namespace and return the ``result``
    of the last JSON line it prints; raises RuntimeError with its output when it fails."""
    command = [sys.executable, script, "--json", *args]
    completed = subprocess.run(
        private_network_command(command), capture_output=True, text=True, check=False
    )
    lines = [line for line in completed.stdout.splitlines() if line.startswith("{")]
    if completed.returncode != 0 or not lines:
        raise RuntimeError(
            f"bench {name} failed:\n{completed.stdout[-2000:]}\n{completed.stderr[-2000:]}"
        )
    return dict(json.loads(lines[-1])["result"])
