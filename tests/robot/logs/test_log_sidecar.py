"""Tests of the log sidecar: atomic JSON round trip and a clear error for a bad file."""

from __future__ import annotations

from pathlib import Path

import pytest

from robot.logs.log_sidecar import LogSidecar, LogSidecarError, SeenProcess


def test_sidecar_round_trips_and_sits_beside_its_log(tmp_path: Path) -> None:
    log = tmp_path / "run.lcmlog"
    sidecar = LogSidecar("run.lcmlog", 1.5, "abc123-dirty", ".*", "memq://", stopped_s=9.0)
    sidecar.robot_ids.append(77)
    sidecar.processes.append(SeenProcess("sim", "host", 12, 2.0))
    path = LogSidecar.path_for(log)

    sidecar.write(path)

    assert path == tmp_path / "run.lcmlog.json"
    assert LogSidecar.read(path) == sidecar
    assert [p.name for p in tmp_path.iterdir()] == ["run.lcmlog.json"]  # no temp file left
    assert path.stat().st_mode & 0o044 == 0o044


def test_a_file_that_is_not_a_sidecar_is_refused_with_its_name(tmp_path: Path) -> None:
    path = tmp_path / "x.json"
    path.write_text('{"log_file": "x"}')
    with pytest.raises(LogSidecarError, match="x.json: not a log sidecar"):
        LogSidecar.read(path)
