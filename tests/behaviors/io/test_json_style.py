"""Tests of the behavior-file JSON style (the seed's Figure 5.5)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from behaviors.io import BehaviorLibrary, json_style

LIBRARY = BehaviorLibrary()
SEED = Path(__file__).parent / "data" / "seed_figure_5_5.json"

json_values = st.recursive(
    st.none() | st.booleans() | st.integers(-10**6, 10**6) | st.text(max_size=8)
    | st.floats(allow_nan=False, allow_infinity=False),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=6), inner,
                                                                max_size=4),
    max_leaves=20)


def test_keys_have_a_space_either_side_of_the_colon_and_two_space_indent() -> None:
    assert json_style.dumps({"a": 1, "b": "x"}) == '{\n  "a" : 1,\n  "b" : "x"\n}\n'


def test_nested_objects_indent_by_two_more_spaces() -> None:
    assert json_style.dumps({"pose": {"x": 0.5}}) == '{\n  "pose" : {\n    "x" : 0.5\n  }\n}\n'


def test_empty_lists_and_objects_are_written_with_a_space() -> None:
    assert json_style.dumps({"children": [], "extra": {}}) == \
        '{\n  "children" : [ ],\n  "extra" : { }\n}\n'


def test_arrays_of_numbers_stay_on_one_line() -> None:
    assert json_style.dumps([0.5, 1, -2.25]) == "[ 0.5, 1, -2.25 ]\n"


def test_arrays_of_objects_open_inline_and_do_not_deepen_the_indent() -> None:
    text = json_style.dumps({"children": [{"name": "a"}, {"name": "b"}]})
    assert text == ('{\n  "children" : [ {\n    "name" : "a"\n  }, {\n    "name" : "b"\n  } ]\n'
                    '}\n')


def test_floats_keep_a_decimal_point_and_strings_keep_non_ascii() -> None:
    assert json_style.dumps([1.0, 0.135, "Tür"]) == '[ 1.0, 0.135, "Tür" ]\n'


def test_booleans_and_null_are_json_literals() -> None:
    assert json_style.dumps([True, False, None]) == "[ true, false, null ]\n"


@given(json_values)
def test_the_text_parses_back_to_the_same_value(value: object) -> None:
    assert json.loads(json_style.dumps(value)) == value


@pytest.mark.parametrize("name", LIBRARY.files())
def test_every_library_file_is_written_in_the_house_style(name: str) -> None:
    text = (LIBRARY.root / name).read_text(encoding="utf-8")
    assert json_style.dumps(json.loads(text)) == text


def test_the_seed_figure_uses_the_same_separators() -> None:
    text = SEED.read_text(encoding="utf-8")
    restyled = json_style.dumps(json.loads(text))
    assert [line.strip() for line in restyled.splitlines()] == \
        [line.strip() for line in text.splitlines()]
