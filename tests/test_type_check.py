"""The type checker passes over the behavior layer and the executors (setup.cfg's mypy)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.slow


def test_executors_and_node_types_type_check() -> None:
    pytest.importorskip("mypy", reason="mypy comes with the [dev] extra: pip install -e .[dev]")
    # executors are generic in their state, and states in their definition, so an executor
    # reads its own definition's fields without asserting its type
    result = subprocess.run(
        [sys.executable, "-m", "mypy", "behaviors", "robot/behavior"],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert result.returncode == 0, result.stdout + result.stderr
