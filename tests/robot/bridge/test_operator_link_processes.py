"""bin/behavior behind its operator link bridge, and operators with and without the key, over
loopback multicast."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import lcm
import pytest
from operator_ui.client.behavior_client import BehaviorClient

from behaviors.link.operator_key import load_key, new_key, write_key
from lcmtypes import channels, heartbeat_t

REPO = Path(__file__).resolve().parents[3]
NODE = "/Approach door/Head up"
pytestmark = pytest.mark.slow


@pytest.fixture
def env(two_networks_env: dict[str, str]) -> dict[str, str]:
    return two_networks_env


@pytest.fixture
def robot(env: dict[str, str]) -> Iterator[subprocess.Popen[str]]:
    process = subprocess.Popen(
        [sys.executable, "-m", "robot.behavior.behavior_command", "door/DoorTraversal.json"],
        cwd=REPO,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    try:
        yield process
    finally:
        if process.poll() is None:
            process.send_signal(signal.SIGTERM)
            try:
                process.wait(10)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()


def client(env: dict[str, str], *args: str, key: str | None = None) -> Any:
    if key is not None:
        env = {**env, "HUMANOID_OPERATOR_KEY": key}
    return subprocess.run(
        [sys.executable, "-m", "operator_ui.client.behavior_client_command", *args],
        cwd=REPO,
        env=env,
        capture_output=True,
        text=True,
        timeout=90,
    )


def test_only_the_keyed_operator_edits_and_replays_change_nothing(
    env: dict[str, str], robot: subprocess.Popen[str], tmp_path: Path
) -> None:
    link = lcm.LCM(env["HUMANOID_OPERATOR_LINK_URL"])
    captured: list[tuple[str, bytes]] = []
    link.subscribe(channels.signed(channels.BEHAVIOR_TREE), lambda c, d: captured.append((c, d)))
    beats: list[Any] = []
    internal = lcm.LCM(env["LCM_DEFAULT_URL"])
    internal.subscribe(channels.HEARTBEAT, lambda c, d: beats.append(heartbeat_t.decode(d)))

    edit = client(env, "--timeout", "20", "set", NODE, "pitchInDegrees", "20.0")
    assert edit.returncode == 0, edit.stdout + edit.stderr
    back = client(env, "--timeout", "20", "set", NODE, "pitchInDegrees", "10.0")
    assert back.returncode == 0, back.stdout + back.stderr
    while link.handle_timeout(0) > 0:
        pass
    assert captured, "the keyed client sent nothing signed"
    for channel, data in captured:  # fresh enough not to be stale: refused as replays
        link.publish(channel, data)

    none = str(tmp_path / "none.key")
    # an unkeyed client's requests for full payloads are refused too: it waits for the robot's
    # rolling keyframe, which a loaded host can stretch past a few seconds
    unkeyed = client(env, "--timeout", "20", "set", NODE, "pitchInDegrees", "-5.0", key=none)
    assert unkeyed.returncode == 4, unkeyed.stdout + unkeyed.stderr
    assert "UNKEYED" in unkeyed.stderr
    assert "the robot refuses this operator" in unkeyed.stderr and "unsigned" in unkeyed.stderr

    other = tmp_path / "other.key"
    write_key(other, new_key())
    wrong = client(env, "--timeout", "20", "set", NODE, "pitchInDegrees", "-5.0", key=str(other))
    assert wrong.returncode == 4 and "wrong-key" in wrong.stderr, wrong.stdout + wrong.stderr

    deadline = time.monotonic() + 20
    counts = ""
    while time.monotonic() < deadline:
        internal.handle_timeout(100)
        behavior = [b for b in beats if b.process_name == "behavior"]
        counts = behavior[-1].rejections if behavior else ""
        if "replayed" in counts and "unsigned" in counts and "wrong-key" in counts:
            break
    assert "link/SIGNED_BEHAVIOR_TREE replayed=" in counts, counts
    assert "link/BEHAVIOR_TREE unsigned=" in counts, counts
    assert "link/SIGNED_BEHAVIOR_TREE wrong-key=" in counts, counts
    # the replayed 20.0 did not come back, the refused -5.0 never landed
    key = load_key(Path(env["HUMANOID_OPERATOR_KEY"]))
    reader = BehaviorClient(lcm.LCM(env["HUMANOID_OPERATOR_LINK_URL"]), key=key)
    assert reader.wait_for_robot(20)
    reader.loop.run_until(lambda: False, 1.0)
    assert reader.find(NODE).definition.values()["pitchInDegrees"] == 10.0
    assert robot.poll() is None


def test_the_robot_needs_a_key_or_says_how_to_run_without(
    env: dict[str, str], tmp_path: Path
) -> None:
    result = subprocess.run(
        [sys.executable, "-m", "robot.behavior.behavior_command", "door/DoorTraversal.json"],
        cwd=REPO,
        env={**env, "HUMANOID_OPERATOR_KEY": str(tmp_path / "none.key")},
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert result.returncode == 2
    assert "no operator key at" in result.stderr and "--no-operator-link" in result.stderr
