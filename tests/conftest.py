"""Settings every test process needs before any test module is imported."""

from __future__ import annotations

import os
from pathlib import Path

import lcm
import pytest
from hypothesis import settings

from behaviors.link.operator_key import new_key, write_key

# MuJoCo fixes its GL backend when first imported; offscreen rendering here needs EGL
os.environ.setdefault("MUJOCO_GL", "egl")

# hypothesis's per-example deadline is a wall-clock assertion, which a loaded host fails
settings.register_profile("no-deadline", deadline=None)
settings.load_profile("no-deadline")


@pytest.fixture
def two_networks_env(tmp_path: Path) -> dict[str, str]:
    """Environment for robot processes on a robot network and an operator link of the test's own
    (loopback multicast), with an operator key file made for the test."""
    port = 7900 + os.getpid() % 80
    robot_url = f"udpm://239.255.76.67:{port}?ttl=0&recv_buf_size=4194304"
    link_url = f"udpm://239.255.76.68:{port + 1}?ttl=0&recv_buf_size=4194304"
    try:
        lcm.LCM(link_url)
    except RuntimeError as error:
        pytest.skip(f"no LCM multicast here ({error}); bin/test gives a private network namespace")
    write_key(tmp_path / "robot.key", new_key())
    return {
        **os.environ,
        "LCM_DEFAULT_URL": robot_url,
        "HUMANOID_OPERATOR_LINK_URL": link_url,
        "HUMANOID_OPERATOR_KEY": str(tmp_path / "robot.key"),
    }
