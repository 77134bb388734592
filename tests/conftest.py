"""Settings every test process needs before any test module is imported."""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import pytest
from hypothesis import settings
from _pytest.runner import runtestprotocol

from behaviors.link.operator_key import new_key, write_key
from tests.lcm_multicast import multicast_url

# tests assert no wall-clock time: Hypothesis's per-example deadline is one, and a loaded host
# trips it
settings.register_profile("no-deadline", deadline=None)
settings.load_profile("no-deadline")

# MuJoCo fixes its GL backend when first imported; offscreen rendering here needs EGL
os.environ.setdefault("MUJOCO_GL", "egl")


@pytest.fixture
def multicast() -> None:
    """Skips the test where LCM multicast is not available (bin/test provides it)."""
    multicast_url(7799)


@pytest.fixture
def two_networks_env(tmp_path: Path) -> dict[str, str]:
    """Environment for robot processes on a robot network and an operator link of the test's own
    (loopback multicast), with an operator key file made for the test."""
    port = 7900 + os.getpid() % 80
    robot_url = multicast_url(port)
    link_url = multicast_url(port + 1, group="239.255.76.68")
    write_key(tmp_path / "robot.key", new_key())
    return {
        **os.environ,
        "LCM_DEFAULT_URL": robot_url,
        "HUMANOID_OPERATOR_LINK_URL": link_url,
        "HUMANOID_OPERATOR_KEY": str(tmp_path / "robot.key"),
    }


# bin/test runs the whole suite as two pytest processes, each in a network namespace of its own,
# sharing this folder: a test file runs in the process that claims it first, so the two take the
# next file in turn as each becomes free
_CLAIMS = os.environ.get("HUMANOID_TEST_CLAIMS")
_claimed: dict[str, bool] = {}
_positions: dict[str, int] = {}


def _file_of(item: pytest.Item) -> str:
    return item.nodeid.split("::")[0]


def _claim(test_file: str) -> bool:
    mine = _claimed.get(test_file)
    if mine is None:
        token = Path(_CLAIMS or "") / hashlib.sha256(test_file.encode()).hexdigest()[:32]
        try:
            os.close(os.open(token, os.O_CREAT | os.O_EXCL | os.O_WRONLY))
            mine = True
        except FileExistsError:
            mine = False
        _claimed[test_file] = mine
    return mine


def _next_mine(item: pytest.Item) -> pytest.Item | None:
    """The next test this process runs (claiming the next file it can as this file ends), so
    that fixtures are torn down as far as that test needs and no further."""
    items = item.session.items
    if not _positions:
        _positions.update((later.nodeid, index) for index, later in enumerate(items))
    for later in items[_positions[item.nodeid] + 1 :]:
        if _file_of(later) == _file_of(item) or _claim(_file_of(later)):
            return later
    return None


@pytest.hookimpl(tryfirst=True)
def pytest_runtest_protocol(item: pytest.Item, nextitem: pytest.Item | None) -> bool | None:
    """Runs a test only if this process holds its file's claim (always, outside bin/test)."""
    if _CLAIMS is None:
        return None
    if _claim(_file_of(item)):
        item.ihook.pytest_runtest_logstart(nodeid=item.nodeid, location=item.location)
        runtestprotocol(item, nextitem=_next_mine(item))
        item.ihook.pytest_runtest_logfinish(nodeid=item.nodeid, location=item.location)
    return True  # run here, or by the process holding the claim


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """With shards, the files that hold slow tests come first: the long ones are taken early and
    the short ones even out the end."""
    if _CLAIMS is None:
        return
    slow_files = {_file_of(item) for item in items if item.get_closest_marker("slow")}
    items.sort(key=lambda item: _file_of(item) not in slow_files)  # stable: order kept within
