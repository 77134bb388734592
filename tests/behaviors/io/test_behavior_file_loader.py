"""Tests of BehaviorFileLoader: the seed format and library load; bad files are rejected clearly."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from behaviors.io import (
    BehaviorFileError,
    BehaviorFileLoader,
    BehaviorLibrary,
    LoadProblem,
    json_style,
)
from behaviors.registry import NODE_TYPES

SEED = Path(__file__).parent / "data" / "seed_figure_5_5.json"
LIBRARY = BehaviorLibrary()


def node(json_type: str, name: str, *children: dict[str, Any], **fields: Any) -> dict[str, Any]:
    """A node with every structure key; type-specific fields not given are left out."""
    return {"type": json_type, "name": name, "notes": "", "children": list(children), **fields}


def wait(name: str, after: str = "Previous", **fields: Any) -> dict[str, Any]:
    return node("WaitActionDefinition", name, executeAfterAction=after,
                **{"waitDuration": 1.0, **fields})


def goto(name: str, target: str) -> dict[str, Any]:
    return node("GotoNodeDefinition", name, executeAfterAction="Previous", nodeToGoto=target)


def sequence(name: str, *children: dict[str, Any]) -> dict[str, Any]:
    return node("ActionSequenceDefinition", name, *children)


def write(library: Path, name: str, content: dict[str, Any] | str) -> Path:
    path = library / name
    path.parent.mkdir(parents=True, exist_ok=True)
    text = content if isinstance(content, str) else json_style.dumps(content)
    path.write_text(text, encoding="utf-8")
    return path


def snapshot(folder: Path) -> dict[str, bytes]:
    return {str(path.relative_to(folder)): path.read_bytes()
            for path in sorted(folder.rglob("*")) if path.is_file()}


def problems(library: Path, name: str) -> list[LoadProblem]:
    """The problems of a file that must fail to load; checks that nothing on disk changed."""
    before = snapshot(library)
    with pytest.raises(BehaviorFileError) as raised:
        BehaviorFileLoader(BehaviorLibrary(library)).load(name)
    assert snapshot(library) == before
    assert raised.value.problems and all(problem.is_error for problem in raised.value.problems)
    assert str(raised.value) == "\n".join(str(problem) for problem in raised.value.problems)
    return raised.value.problems


def only_problem(library: Path, name: str) -> LoadProblem:
    found = problems(library, name)
    assert len(found) == 1, found
    return found[0]


def test_the_seed_excerpt_validates_with_warnings_only() -> None:
    loaded = BehaviorFileLoader().load(str(SEED))
    assert all(not warning.is_error for warning in loaded.warnings)
    assert loaded.root.json_type == "DoorTraversalDefinition"
    assert [leaf.name for leaf in loaded.root.leaves()] == [
        "Head up", "Aquire YOLO door panel", "Is robot close to panel", "Goto pre-approach",
        "Approach close enough to identify type"]
    panel = list(loaded.root.leaves())[1]
    assert panel.scene_object_definition["yoloClassName"] == "door_panel"  # type: ignore
    assert panel.nominal_object_pose["x"] == 2.457  # type: ignore[attr-defined]


def test_the_seed_excerpt_warns_about_each_missing_field_with_its_default() -> None:
    loaded = BehaviorFileLoader().load(str(SEED))
    by_path = {warning.path: warning for warning in loaded.warnings}
    assert by_path["$.ajarAngleInDegrees"].reason == "missing field; using the default 5.0"
    assert by_path["$.ajarAngleInDegrees"].file == str(SEED)


@pytest.mark.parametrize("name", LIBRARY.files())
def test_every_library_file_loads_without_errors(name: str) -> None:
    loaded = BehaviorFileLoader().load(name)
    assert loaded.files[0] == name
    assert loaded.root.name == name
    assert [str(warning) for warning in loaded.warnings] == []


def test_every_node_type_is_used_somewhere_in_the_library() -> None:
    used = {node.json_type for name in LIBRARY.files()
            for node in BehaviorFileLoader().load(name).root.walk()}
    assert {row.json_type for row in NODE_TYPES} - used == set()


def test_a_file_reference_loads_as_a_subtree_marked_with_its_file() -> None:
    loaded = BehaviorFileLoader().load("door/DoorTraversal.json")
    referenced = [node for node in loaded.root.walk() if node.file_reference]
    assert {node.file_reference for node in referenced} >= {"door/LeftPushDoor.json"}
    assert all(node.name == node.file_reference for node in referenced)
    assert loaded.files[0] == "door/DoorTraversal.json" and len(loaded.files) > 1


def test_a_file_loads_by_library_name_and_by_path_alike() -> None:
    by_name = BehaviorFileLoader().load("gestures/Wave.json")
    by_path = BehaviorFileLoader().load(str(LIBRARY.root / "gestures" / "Wave.json"))
    assert [n.values() for n in by_name.root.walk()] == [n.values() for n in by_path.root.walk()]


def test_invalid_json_is_rejected_with_its_line(tmp_path: Path) -> None:
    write(tmp_path, "bad.json", '{\n  "type" : "WaitActionDefinition",\n  "name" : ,\n}\n')
    problem = only_problem(tmp_path, "bad.json")
    assert (problem.file, problem.path) == ("bad.json", "$")
    assert problem.reason.startswith("invalid JSON at line 3 column")


def test_truncated_json_is_reported_as_truncated(tmp_path: Path) -> None:
    text = (LIBRARY.root / "gestures" / "Wave.json").read_text(encoding="utf-8")
    write(tmp_path, "cut.json", text[:-4])
    problem = only_problem(tmp_path, "cut.json")
    assert (problem.file, problem.path) == ("cut.json", "$")
    assert problem.reason.startswith("truncated JSON at line")


def test_json_cut_inside_a_string_is_reported_as_truncated(tmp_path: Path) -> None:
    text = (LIBRARY.root / "gestures" / "Wave.json").read_text(encoding="utf-8")
    write(tmp_path, "cut.json", text[:text.index("Raise right arm") + 5])
    assert only_problem(tmp_path, "cut.json").reason.startswith("truncated JSON")


def test_an_unknown_type_suggests_the_closest(tmp_path: Path) -> None:
    write(tmp_path, "a.json", sequence("a.json", node("WaitActonDefinition", "w")))
    problem = only_problem(tmp_path, "a.json")
    assert (problem.file, problem.path) == ("a.json", "$.children[0].type")
    assert "unknown node type 'WaitActonDefinition'; did you mean 'WaitActionDefinition'?" \
        in problem.reason


def test_a_missing_type_is_rejected(tmp_path: Path) -> None:
    write(tmp_path, "a.json", sequence("a.json", {"name": "w"}))
    problem = only_problem(tmp_path, "a.json")
    assert problem.path == "$.children[0]" and "missing \"type\"" in problem.reason


def test_an_unknown_field_suggests_the_closest(tmp_path: Path) -> None:
    write(tmp_path, "a.json", sequence("a.json", wait("w", waitDuraton=2.0)))
    problem = only_problem(tmp_path, "a.json")
    assert problem.path == "$.children[0].waitDuraton"
    assert problem.reason == ("unknown field 'waitDuraton' of WaitActionDefinition; "
                              "did you mean 'waitDuration'?")


def test_an_unknown_field_with_nothing_close_lists_each_known_field_once(tmp_path: Path) -> None:
    write(tmp_path, "a.json", sequence("a.json", wait("w", zzz=1)))
    known = only_problem(tmp_path, "a.json").reason.split("known: ")[1].split(", ")
    assert known == ["type", "name", "notes", "children", "executeAfterAction", "waitDuration"]


@pytest.mark.parametrize("field, value, reason", [
    ("waitDuration", "long", "expected a number [s], got a string 'long'"),
    ("waitDuration", True, "expected a number [s], got a boolean True"),
    ("waitDuration", -1.0, "expected at least 0, got -1"),
    ("executeAfterAction", 3, "expected a string, got a number 3"),
    ("name", None, "expected a string, got null"),
])
def test_a_wrong_value_type_is_rejected_at_its_field(tmp_path: Path, field: str, value: Any,
                                                     reason: str) -> None:
    child = wait("w")
    child[field] = value
    write(tmp_path, "a.json", sequence("a.json", child))
    problem = only_problem(tmp_path, "a.json")
    assert (problem.path, problem.reason) == (f"$.children[0].{field}", reason)


def test_a_bad_value_deep_in_a_record_list_has_the_full_json_path(tmp_path: Path) -> None:
    walk = node("WalkActionDefinition", "walk", executeAfterAction="Previous",
                footsteps=[{"side": "LEFT"}, {"side": "RIGHT", "x": "far"}])
    write(tmp_path, "a.json", sequence("a.json", walk))
    problem = only_problem(tmp_path, "a.json")
    assert problem.path == "$.children[0].footsteps[1].x"


@pytest.mark.parametrize("constant", ["NaN", "Infinity", "-Infinity"])
def test_non_finite_numbers_are_rejected(tmp_path: Path, constant: str) -> None:
    text = json_style.dumps(sequence("a.json", wait("w"))).replace(
        '"waitDuration" : 1.0', f'"waitDuration" : {constant}')
    write(tmp_path, "a.json", text)
    problem = only_problem(tmp_path, "a.json")
    assert problem.path == "$.children[0].waitDuration"
    assert "finite" in problem.reason


def test_a_number_too_large_for_a_float_is_rejected(tmp_path: Path) -> None:
    text = json_style.dumps(sequence("a.json", wait("w"))).replace(
        '"waitDuration" : 1.0', '"waitDuration" : 1' + "0" * 400)
    write(tmp_path, "a.json", text)
    assert only_problem(tmp_path, "a.json").path == "$.children[0].waitDuration"


def test_a_duplicate_key_is_rejected_naming_the_key(tmp_path: Path) -> None:
    text = json_style.dumps(sequence("a.json", wait("w"))).replace(
        '"waitDuration" : 1.0', '"waitDuration" : 1.0,\n    "waitDuration" : 2.0')
    write(tmp_path, "a.json", text)
    problem = only_problem(tmp_path, "a.json")
    assert "'waitDuration' appears twice" in problem.reason


def test_a_dangling_execute_after_action_is_rejected_with_a_suggestion(tmp_path: Path) -> None:
    write(tmp_path, "a.json", sequence("a.json", wait("first"), wait("second", after="frist")))
    problem = only_problem(tmp_path, "a.json")
    assert problem.path == "$.children[1].executeAfterAction"
    assert "no node named 'frist'" in problem.reason and "did you mean 'first'?" in problem.reason


def test_execute_after_action_naming_a_later_node_is_dangling(tmp_path: Path) -> None:
    write(tmp_path, "a.json", sequence("a.json", wait("first", after="second"), wait("second")))
    assert only_problem(tmp_path, "a.json").path == "$.children[0].executeAfterAction"


def test_execute_after_action_may_name_an_ancestor_or_a_preceding_node(tmp_path: Path) -> None:
    write(tmp_path, "a.json", sequence("a.json", sequence("group", wait("inner", after="group")),
                                       wait("outer", after="group"), wait("last", after="inner")))
    BehaviorFileLoader(BehaviorLibrary(tmp_path)).load("a.json")


def test_a_dangling_goto_target_is_rejected(tmp_path: Path) -> None:
    write(tmp_path, "a.json", sequence("a.json", goto("jump", "Nowhere"), wait("w")))
    problem = only_problem(tmp_path, "a.json")
    assert problem.path == "$.children[0].nodeToGoto"
    assert "no node named 'Nowhere'" in problem.reason


def test_a_goto_may_name_any_node_or_next(tmp_path: Path) -> None:
    write(tmp_path, "a.json", sequence("a.json", goto("back", "w"), goto("on", "Next"), wait("w")))
    BehaviorFileLoader(BehaviorLibrary(tmp_path)).load("a.json")


def test_a_cycle_of_file_references_is_rejected(tmp_path: Path) -> None:
    write(tmp_path, "a.json", sequence("a.json", {"file": "b.json"}))
    write(tmp_path, "b.json", sequence("b.json", {"file": "a.json"}))
    problem = only_problem(tmp_path, "a.json")
    assert (problem.file, problem.path) == ("b.json", "$.children[0].file")
    assert problem.reason == "file references form a cycle: a.json -> b.json -> a.json"


def test_a_file_referencing_itself_is_a_cycle(tmp_path: Path) -> None:
    write(tmp_path, "a.json", sequence("a.json", {"file": "a.json"}))
    assert "cycle" in only_problem(tmp_path, "a.json").reason


def test_the_same_file_referenced_twice_is_not_a_cycle(tmp_path: Path) -> None:
    write(tmp_path, "a.json", sequence("a.json", {"file": "part.json"}, {"file": "part.json"}))
    write(tmp_path, "part.json", sequence("part.json", wait("w")))
    loaded = BehaviorFileLoader(BehaviorLibrary(tmp_path)).load("a.json")
    assert [child.file_reference for child in loaded.root.children] == ["part.json"] * 2


def test_a_missing_referenced_file_is_rejected(tmp_path: Path) -> None:
    write(tmp_path, "a.json", sequence("a.json", {"file": "sub/missing.json"}))
    problem = only_problem(tmp_path, "a.json")
    assert (problem.file, problem.path) == ("a.json", "$.children[0].file")
    assert "referenced file 'sub/missing.json' does not exist" in problem.reason


def test_a_file_reference_with_other_keys_is_rejected(tmp_path: Path) -> None:
    write(tmp_path, "a.json", sequence("a.json", {"file": "part.json", "name": "x"}))
    write(tmp_path, "part.json", sequence("part.json"))
    assert only_problem(tmp_path, "a.json").path == "$.children[0].name"


def test_a_problem_in_a_referenced_file_names_that_file(tmp_path: Path) -> None:
    write(tmp_path, "a.json", sequence("a.json", {"file": "part.json"}))
    write(tmp_path, "part.json", sequence("part.json", wait("w", waitDuration="x")))
    problem = only_problem(tmp_path, "a.json")
    assert (problem.file, problem.path) == ("part.json", "$.children[0].waitDuration")


def test_a_leaf_with_children_is_rejected(tmp_path: Path) -> None:
    write(tmp_path, "a.json", sequence("a.json", wait("parent") | {"children": [wait("child")]}))
    problem = only_problem(tmp_path, "a.json")
    assert problem.path == "$.children[0].children"
    assert "leaf" in problem.reason


def test_children_must_be_a_list_of_node_objects(tmp_path: Path) -> None:
    write(tmp_path, "a.json", sequence("a.json") | {"children": [3]})
    assert only_problem(tmp_path, "a.json").reason.startswith("expected a node object")
    write(tmp_path, "b.json", sequence("b.json") | {"children": {}})
    assert only_problem(tmp_path, "b.json").path == "$.children"


def test_a_missing_file_is_rejected(tmp_path: Path) -> None:
    assert "no such file" in only_problem(tmp_path, "nothing.json").reason


def test_every_problem_of_a_file_is_reported_at_once(tmp_path: Path) -> None:
    write(tmp_path, "a.json", sequence("a.json", wait("w", waitDuration="x"),
                                       wait("v", after="nobody", wakeUp=1)))
    paths = {problem.path for problem in problems(tmp_path, "a.json")}
    assert paths == {"$.children[0].waitDuration", "$.children[1].wakeUp",
                     "$.children[1].executeAfterAction"}


def test_a_missing_field_takes_its_default_with_a_warning(tmp_path: Path) -> None:
    child = wait("w")
    del child["waitDuration"]
    write(tmp_path, "a.json", sequence("a.json", child))
    loaded = BehaviorFileLoader(BehaviorLibrary(tmp_path)).load("a.json")
    assert loaded.root.children[0].wait_duration == 1.0  # type: ignore[attr-defined]
    assert loaded.warnings == [LoadProblem("a.json", "$.children[0].waitDuration",
                                           "missing field; using the default 1.0", False)]


def test_a_root_not_named_by_its_library_path_is_a_warning(tmp_path: Path) -> None:
    write(tmp_path, "sub/a.json", sequence("Something else"))
    loaded = BehaviorFileLoader(BehaviorLibrary(tmp_path)).load("sub/a.json")
    assert [(w.path, w.is_error) for w in loaded.warnings] == [("$.name", False)]
    assert "should be 'sub/a.json'" in loaded.warnings[0].reason


def test_a_failed_load_leaves_an_earlier_load_intact(tmp_path: Path) -> None:
    write(tmp_path, "good.json", sequence("good.json", wait("w")))
    write(tmp_path, "bad.json", json.dumps(sequence("bad.json", wait("w", waitDuration="x"))))
    loader = BehaviorFileLoader(BehaviorLibrary(tmp_path))
    good = loader.load("good.json")
    before = [node.values() for node in good.root.walk()]
    with pytest.raises(BehaviorFileError):
        loader.load("bad.json")
    assert [node.values() for node in good.root.walk()] == before
    assert loader.load("good.json").warnings == []
