"""Tests of bin/behaviors: validate, show, format and types."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from behaviors.cli.behaviors_command import main
from behaviors.io import BehaviorLibrary, json_style
from behaviors.registry import NODE_TYPES

LIBRARY = BehaviorLibrary()
Capture = pytest.CaptureFixture[str]


def write(folder: Path, name: str, content: object) -> Path:
    path = folder / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(content if isinstance(content, str) else json_style.dumps(content), "utf-8")
    return path


def sequence(name: str, *children: object) -> dict[str, object]:
    return {"type": "ActionSequenceDefinition", "name": name, "notes": "",
            "children": list(children)}


def wait(name: str, **fields: object) -> dict[str, object]:
    return {"type": "WaitActionDefinition", "name": name, "notes": "", "children": [],
            "executeAfterAction": "Previous", "waitDuration": 1.0, **fields}


def snapshot(folder: Path) -> dict[Path, bytes]:
    return {path: path.read_bytes() for path in folder.rglob("*.json")}


def test_validate_exits_zero_on_the_whole_library(capsys: Capture) -> None:
    assert main(["validate", *LIBRARY.files()]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == len(LIBRARY.files())
    assert all(": valid (" in line and "0 warnings" in line for line in lines)


def test_validate_prints_one_line_per_problem_naming_file_and_path(tmp_path: Path,
                                                                    capsys: Capture) -> None:
    write(tmp_path, "bad.json", sequence("bad.json", wait("w", waitDuration="x"),
                                         wait("v", waitDurationn=1)))
    before = snapshot(tmp_path)
    assert main(["validate", "--library", str(tmp_path), "bad.json"]) == 1
    lines = capsys.readouterr().out.splitlines()
    assert lines == [
        "bad.json: $.children[0].waitDuration: error: expected a number [s], got a string 'x'",
        "bad.json: $.children[1].waitDurationn: error: unknown field 'waitDurationn' of "
        "WaitActionDefinition; did you mean 'waitDuration'?",
    ]
    assert snapshot(tmp_path) == before


def test_validate_reports_warnings_and_still_passes(tmp_path: Path, capsys: Capture) -> None:
    child = wait("w")
    del child["waitDuration"]
    write(tmp_path, "a.json", sequence("a.json", child))
    assert main(["validate", "--library", str(tmp_path), "a.json"]) == 0
    out = capsys.readouterr().out
    assert "a.json: $.children[0].waitDuration: warning: missing field" in out
    assert "a.json: valid (2 nodes from 1 file, 1 warnings)" in out


def test_validate_fails_when_any_file_fails(tmp_path: Path, capsys: Capture) -> None:
    write(tmp_path, "good.json", sequence("good.json"))
    write(tmp_path, "bad.json", "{")
    assert main(["validate", "--library", str(tmp_path), "good.json", "bad.json"]) == 1
    out = capsys.readouterr().out
    assert "good.json: valid" in out and "bad.json: $: error: truncated JSON" in out


def test_show_prints_an_outline(capsys: Capture) -> None:
    assert main(["show", "gestures/Wave.json"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "gestures/Wave.json  [ActionSequence]"
    assert lines[1].startswith("├── Open gripper  [EZGripperAction]")
    assert lines[2].startswith("├── Raise right arm  [ArmAction]  after: Beginning")
    assert any(line.startswith("│   ├── More waves  [ConditionNode]") for line in lines)
    assert lines[-1].startswith("└── Lower right arm  [ArmAction]")


def test_show_brief_leaves_out_the_field_summaries(capsys: Capture) -> None:
    assert main(["show", "--brief", "gestures/Wave.json"]) == 0
    brief = capsys.readouterr().out
    main(["show", "gestures/Wave.json"])
    detailed = capsys.readouterr().out
    assert " — " not in brief and " — " in detailed
    assert len(brief.splitlines()) == len(detailed.splitlines())


def test_show_marks_subtrees_from_other_files(capsys: Capture) -> None:
    assert main(["show", "--brief", "door/DoorTraversal.json"]) == 0
    assert "(file door/LeftPushDoor.json)" in capsys.readouterr().out


def test_show_of_a_bad_file_prints_its_problems_and_fails(tmp_path: Path, capsys: Capture) -> None:
    write(tmp_path, "bad.json", sequence("bad.json", {"type": "Nope"}))
    assert main(["show", "--library", str(tmp_path), "bad.json"]) == 1
    assert capsys.readouterr().out.startswith("bad.json: $.children[0].type: error: unknown node")


def test_format_check_passes_on_the_library_and_changes_nothing(capsys: Capture) -> None:
    before = snapshot(LIBRARY.root)
    assert main(["format", "--check", *LIBRARY.files()]) == 0
    assert capsys.readouterr().out == ""
    assert snapshot(LIBRARY.root) == before


@pytest.fixture
def reindented(tmp_path: Path) -> Path:
    """A library copy whose Wave.json is written with four-space json.dumps indentation."""
    shutil.copytree(LIBRARY.root, tmp_path / "library")
    path = tmp_path / "library" / "gestures" / "Wave.json"
    path.write_text(json.dumps(json.loads(path.read_text("utf-8")), indent=4) + "\n", "utf-8")
    return tmp_path / "library"


def test_format_check_fails_on_another_indentation_and_leaves_the_file(
        reindented: Path, capsys: Capture) -> None:
    before = snapshot(reindented)
    assert main(["format", "--check", "--library", str(reindented), "gestures/Wave.json"]) == 1
    assert capsys.readouterr().out.strip().endswith("Wave.json: would be reformatted")
    assert snapshot(reindented) == before


def test_format_rewrites_the_file_so_that_check_passes(reindented: Path, capsys: Capture) -> None:
    assert main(["format", "--library", str(reindented), "gestures/Wave.json"]) == 0
    assert "reformatted" in capsys.readouterr().out
    assert main(["format", "--check", "--library", str(reindented), "gestures/Wave.json"]) == 0
    assert (reindented / "gestures" / "Wave.json").read_bytes() == \
        (LIBRARY.root / "gestures" / "Wave.json").read_bytes()


def test_format_leaves_a_bad_file_alone_and_fails(tmp_path: Path, capsys: Capture) -> None:
    write(tmp_path, "bad.json", '{"type" : "Nope"}')
    before = snapshot(tmp_path)
    assert main(["format", "--library", str(tmp_path), "bad.json"]) != 0
    assert "bad.json: $.type: error" in capsys.readouterr().out
    assert snapshot(tmp_path) == before


def test_types_lists_the_twenty_node_types(capsys: Capture) -> None:
    assert main(["types"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 1 + 20
    for row, line in zip(NODE_TYPES, lines[1:]):
        assert line.split()[:3] == [str(row.type_byte), row.json_type,
                                    "leaf" if row.is_leaf else "control"]
        assert line.split()[-1] == row.stem


def test_library_option_resolves_names_and_references_against_the_folder(
        tmp_path: Path, capsys: Capture, monkeypatch: pytest.MonkeyPatch) -> None:
    write(tmp_path / "lib", "main.json", sequence("main.json", {"file": "sub/part.json"}))
    write(tmp_path / "lib", "sub/part.json", sequence("sub/part.json", wait("w")))
    monkeypatch.chdir(tmp_path)
    assert main(["validate", "--library", "lib", "main.json"]) == 0
    assert "main.json: valid (3 nodes from 2 files, 0 warnings)" in capsys.readouterr().out
    assert main(["validate", "main.json"]) == 1
    assert "no such file" in capsys.readouterr().out


def test_a_command_is_required() -> None:
    with pytest.raises(SystemExit) as raised:
        main([])
    assert raised.value.code == 2
