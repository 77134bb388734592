"""Tests of the launch sets: what each starts, options passed through, bad requests refused."""

from __future__ import annotations

from pathlib import Path

import pytest

from behaviors.link.operator_key import new_key, write_key
from robot.launch.process_sets import LaunchError, LaunchOptions, process_set


def fake_checkout(tmp_path: Path, *scripts: str) -> Path:
    (tmp_path / "bin").mkdir()
    for script in scripts:
        (tmp_path / "bin" / script).write_text("#!/bin/sh\n")
    return tmp_path


def test_sim_set_passes_world_seed_and_tree_and_starts_sim_after_its_listeners(
    tmp_path: Path,
) -> None:
    checkout = fake_checkout(tmp_path, "perception")
    options = LaunchOptions(world="door", seed=3, tree="door/DoorTraversal.json")

    specs, notes = process_set("sim", options, checkout)

    by_name = {spec.name: spec for spec in specs}
    assert list(by_name) == ["controller", "estimator", "sim", "perception", "behavior"]
    assert by_name["sim"].argv[1:] == ("--world", "door", "--seed", "3")
    assert by_name["sim"].after == ("controller", "estimator")
    assert by_name["behavior"].argv[1:] == ("door/DoorTraversal.json",)
    assert notes == []


def test_sim_set_says_when_perception_is_missing(tmp_path: Path) -> None:
    specs, notes = process_set("sim", LaunchOptions(), fake_checkout(tmp_path))
    assert "perception" not in [spec.name for spec in specs]
    assert notes == ["perception left out: there is no bin/perception in this checkout"]


def test_record_adds_a_recorder_stopped_last(tmp_path: Path) -> None:
    log = tmp_path / "run.lcmlog"
    specs, _ = process_set("kinematic", LaunchOptions(record=log), fake_checkout(tmp_path))
    assert [spec.name for spec in specs] == ["kinematic-robot", "behavior", "record"]
    assert specs[-1].stop_last and specs[-1].argv[1:] == (str(log),)


@pytest.mark.parametrize(
    ("name", "options", "problem"),
    [
        ("simulation", LaunchOptions(), "unknown set 'simulation'; sets: sim, kinematic, operator"),
        ("kinematic", LaunchOptions(world="door"), "--world and --seed are for the sim set"),
        ("operator", LaunchOptions(), "needs bin/operator"),
    ],
)
def test_bad_requests_are_refused_naming_the_problem(
    tmp_path: Path, name: str, options: LaunchOptions, problem: str
) -> None:
    with pytest.raises(LaunchError, match=problem):
        process_set(name, options, fake_checkout(tmp_path))


def test_an_existing_record_file_is_refused(tmp_path: Path) -> None:
    log = tmp_path / "run.lcmlog"
    log.write_bytes(b"")
    with pytest.raises(LaunchError, match="the file exists"):
        process_set("kinematic", LaunchOptions(record=log), fake_checkout(tmp_path))


def test_operator_set_says_when_the_app_would_run_unkeyed(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    checkout = fake_checkout(tmp_path, "operator")
    monkeypatch.setenv("HUMANOID_OPERATOR_KEY", str(tmp_path / "none.key"))
    specs, notes = process_set("operator", LaunchOptions(), checkout)
    assert [spec.name for spec in specs] == ["operator"]
    assert len(notes) == 1 and "UNKEYED" in notes[0] and "none.key" in notes[0], notes
    write_key(tmp_path / "none.key", new_key())
    assert process_set("operator", LaunchOptions(), checkout)[1] == []
