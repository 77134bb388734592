"""A virtual X display for the operator app's tests (Dear PyGui aborts without one)."""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from robot.process.virtual_display import NoVirtualDisplayError, VirtualDisplay


@pytest.fixture(scope="session")
def display() -> Iterator[str]:
    """Start Xvfb on a free display number and point DISPLAY at it for the whole session."""
    try:
        server = VirtualDisplay()
    except NoVirtualDisplayError as error:
        pytest.skip(f"{error}; the app needs a display")
    previous = os.environ.get("DISPLAY")
    os.environ["DISPLAY"] = server.name
    try:
        yield server.name
    finally:
        if previous is None:
            os.environ.pop("DISPLAY", None)
        else:
            os.environ["DISPLAY"] = previous
        server.close()


CHILD = """
import importlib.util, sys
from pathlib import Path
spec = importlib.util.spec_from_file_location("scenario_module", sys.argv[1])
module = importlib.util.module_from_spec(spec)
spec.loader.exec_module(module)
module.play(sys.argv[2], Path(sys.argv[3]))
"""


def run_scenario(module_file: str, function: str, tmp_path: Path, timeout_s: float = 300) -> None:
    """Run ``play(function, tmp_path)`` of a test module in a fresh interpreter; check it passed.

    Dear PyGui 2.3.1 crashed (SIGSEGV in ``render_dearpygui_frame``) when a test built a new
    context after another test's context had drawn and been destroyed, and a forked child
    cannot start OpenGL; a fresh process per scenario keeps one UI per process, as the app has.
    """
    result = subprocess.run(
        [sys.executable, "-c", CHILD, module_file, function, str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=timeout_s,
    )
    assert result.returncode == 0, (
        f"{function} failed (exit {result.returncode}):\n{result.stdout}{result.stderr}"
    )
