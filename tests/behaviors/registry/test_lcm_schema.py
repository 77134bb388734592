"""Tests of the generated LCM schema: committed sources agree with the field specs."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from behaviors.registry import NODE_TYPES
from behaviors.registry.lcm_schema import LCM_FOLDER, lcm_sources, main


def test_committed_lcm_sources_match_the_field_specs() -> None:
    stale = sorted(name for name, text in lcm_sources().items()
                   if not (LCM_FOLDER / name).is_file()
                   or (LCM_FOLDER / name).read_text(encoding="utf-8") != text)
    assert not stale, (f"lcmtypes/ disagrees with the field specs for {', '.join(stale)}; run "
                       "`python -m behaviors.registry.lcm_schema` and `python -m lcmtypes.build`")


def test_every_node_type_has_a_definition_and_a_state_struct() -> None:
    sources = lcm_sources()
    for row in NODE_TYPES:
        assert f"{row.definition_class.lcm_type_name()}.lcm" in sources
        assert f"{row.state_class.lcm_type_name()}.lcm" in sources


def test_the_tree_message_has_one_array_per_node_type() -> None:
    tree = lcm_sources()["behavior_tree_t.lcm"]
    for row in NODE_TYPES:
        assert f"{row.state_class.lcm_type_name()} {row.stem}[{row.stem}_length];" in tree


def test_every_definition_struct_ends_with_its_modification_records() -> None:
    for row in NODE_TYPES:
        text = lcm_sources()[f"{row.definition_class.lcm_type_name()}.lcm"]
        assert text.rstrip().endswith(
            "  int16_t modified_length;  // the last-modified records, one per field, in field "
            "order:\n"
            "  int64_t modified_numbers[modified_length];\n"
            "  double modified_timestamps_s[modified_length];\n"
            "  int64_t modified_writers[modified_length];\n}"
        )


def test_generated_sources_say_they_are_generated() -> None:
    assert all("do not edit" in text.splitlines()[0] for text in lcm_sources().values())


def test_the_generator_writes_only_what_changed(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(sys, "argv", ["lcm_schema", "--folder", str(tmp_path)])
    main()
    assert capsys.readouterr().out.count("wrote ") == len(lcm_sources())
    main()
    assert capsys.readouterr().out == ""
    assert {path.name for path in tmp_path.iterdir()} == set(lcm_sources())
