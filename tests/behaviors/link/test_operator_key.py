"""The operator key file and bin/operator-key."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

from behaviors.link import operator_key_command
from behaviors.link.operator_key import (
    OperatorKeyError,
    default_key_path,
    key_id,
    load_key,
    new_key,
    write_key,
)


def test_a_written_key_is_readable_by_its_owner_only_and_loads(tmp_path: Path) -> None:
    path = tmp_path / "sub" / "operator.key"
    key = new_key()
    write_key(path, key)
    assert stat.S_IMODE(path.stat().st_mode) == 0o600
    assert load_key(path) == key and len(key_id(key)) == 8


def test_a_key_readable_by_others_is_refused_with_the_fix(tmp_path: Path) -> None:
    path = tmp_path / "operator.key"
    write_key(path, new_key())
    os.chmod(path, 0o644)
    with pytest.raises(OperatorKeyError, match=f"readable by others.*chmod 600 {path}"):
        load_key(path)


def test_a_missing_or_malformed_key_says_how_to_make_one(tmp_path: Path) -> None:
    with pytest.raises(OperatorKeyError, match="no operator key at .*bin/operator-key new"):
        load_key(tmp_path / "none.key")
    bad = tmp_path / "bad.key"
    bad.write_text("not hex at all")
    bad.chmod(0o600)
    with pytest.raises(OperatorKeyError, match="64 hex digits"):
        load_key(bad)


def test_the_environment_names_the_key_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("HUMANOID_OPERATOR_KEY", str(tmp_path / "mine.key"))
    assert default_key_path() == tmp_path / "mine.key"


def test_operator_key_new_show_import(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    robot, operator = tmp_path / "robot.key", tmp_path / "operator.key"
    assert operator_key_command.main(["--key-file", str(robot), "new"]) == 0
    assert operator_key_command.main(["--key-file", str(robot), "new"]) == 1  # no overwrite
    assert operator_key_command.main(["--key-file", str(robot), "new", "--if-missing"]) == 0
    capsys.readouterr()
    assert operator_key_command.main(["--key-file", str(robot), "show"]) == 0
    shown = capsys.readouterr().out
    hex_key = shown.split("key  ")[1].strip()
    assert operator_key_command.main(["--key-file", str(operator), "import", hex_key]) == 0
    assert load_key(operator) == load_key(robot)
    assert operator_key_command.main(["--key-file", str(operator), "import", "abc"]) == 1
    assert "exists" in capsys.readouterr().err
