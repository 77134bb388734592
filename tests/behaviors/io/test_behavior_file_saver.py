"""Tests of saving behavior files: canonical, byte-identical, atomic, references to their files."""

from __future__ import annotations

import os
import shutil
import stat
from pathlib import Path

import pytest

from behaviors.io import (
    BehaviorFileLoader,
    BehaviorLibrary,
    definition_to_json,
    render_files,
    save_tree,
)
from behaviors.nodes.base.common_values import POSE
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.nodes.control.action_sequence_definition import ActionSequenceDefinition
from behaviors.nodes.motion.neck_action_definition import NeckActionDefinition
from behaviors.nodes.motion.pelvis_action_definition import PelvisActionDefinition
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition

LIBRARY = BehaviorLibrary()


def shape(root: NodeDefinition) -> list[tuple[str, dict[str, object], str | None, int]]:
    """Everything a definition tree holds, comparable across loads."""
    return [(node.json_type, node.values(), node.file_reference, len(node.children))
            for node in root.walk()]


@pytest.fixture
def library(tmp_path: Path) -> BehaviorLibrary:
    """A private copy of the behavior library."""
    shutil.copytree(LIBRARY.root, tmp_path / "library")
    return BehaviorLibrary(tmp_path / "library")


@pytest.mark.parametrize("name", LIBRARY.files())
def test_rendering_a_library_file_gives_its_bytes_on_disk(name: str) -> None:
    loaded = BehaviorFileLoader().load(name)
    for path, text in render_files(loaded.root, LIBRARY.root / name, LIBRARY).items():
        assert text.encode("utf-8") == path.read_bytes(), path


@pytest.mark.parametrize("name", LIBRARY.files())
def test_load_save_load_gives_identical_definitions(name: str, library: BehaviorLibrary) -> None:
    loader = BehaviorFileLoader(library)
    first = loader.load(name)
    assert save_tree(first.root, library.root / name, library) == []
    assert shape(loader.load(name).root) == shape(first.root)


def test_the_library_copy_is_untouched_by_saving_it_unchanged(library: BehaviorLibrary) -> None:
    before = {path: path.read_bytes() for path in library.root.rglob("*.json")}
    for name in library.files():
        save_tree(BehaviorFileLoader(library).load(name).root, library.root / name, library)
    assert {path: path.read_bytes() for path in library.root.rglob("*.json")} == before


def test_node_json_has_structure_keys_first_then_fields_in_declaration_order() -> None:
    neck = NeckActionDefinition(name="Head up", pitch_in_degrees=12.0)
    assert list(definition_to_json(neck)) == [
        "type", "name", "notes", "children", "executeAfterAction", "pitchInDegrees",
        "yawInDegrees", "trajectoryDuration"]
    assert definition_to_json(neck)["type"] == "NeckActionDefinition"


def test_saved_lengths_are_rounded_to_millimetres(tmp_path: Path) -> None:
    library = BehaviorLibrary(tmp_path)
    root = ActionSequenceDefinition(name="a.json")
    pelvis = PelvisActionDefinition(name="Lower")
    pelvis.pelvis_pose = POSE.default(x=0.1349159)
    root.children.append(pelvis)
    save_tree(root, tmp_path / "a.json", library)
    assert '"x" : 0.135,' in (tmp_path / "a.json").read_text(encoding="utf-8")


def test_saving_into_a_new_folder_creates_it(tmp_path: Path) -> None:
    library = BehaviorLibrary(tmp_path)
    changed = save_tree(ActionSequenceDefinition(name="new/a.json"), tmp_path / "new/a.json",
                        library)
    assert changed == [tmp_path / "new/a.json"]
    assert BehaviorFileLoader(library).load("new/a.json").warnings == []


def test_file_references_save_back_to_their_own_files(library: BehaviorLibrary) -> None:
    name = "door/DoorTraversal.json"
    loaded = BehaviorFileLoader(library).load(name)
    branch = next(node for node in loaded.root.walk()
                  if node.file_reference == "door/LeftPushDoor.json")
    leaf = next(iter(branch.leaves()))
    leaf.notes = "edited inside the referenced file"
    root_before = (library.root / name).read_bytes()
    changed = save_tree(loaded.root, library.root / name, library)
    assert changed == [library.root / "door/LeftPushDoor.json"]
    assert (library.root / name).read_bytes() == root_before
    assert '"file" : "door/LeftPushDoor.json"' in root_before.decode("utf-8")
    reloaded = BehaviorFileLoader(library).load("door/LeftPushDoor.json")
    assert next(iter(reloaded.root.leaves())).notes == "edited inside the referenced file"


def test_a_failed_rename_leaves_the_old_file_and_no_temporary_file(
        library: BehaviorLibrary, monkeypatch: pytest.MonkeyPatch) -> None:
    name = "gestures/Wave.json"
    path = library.root / name
    before, listing = path.read_bytes(), sorted(os.listdir(path.parent))
    loaded = BehaviorFileLoader(library).load(name)
    loaded.root.notes = "changed"

    def refuse(source: str, target: str) -> None:
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", refuse)
    with pytest.raises(OSError, match="disk full"):
        save_tree(loaded.root, path, library)
    assert path.read_bytes() == before
    assert sorted(os.listdir(path.parent)) == listing


def test_saving_writes_through_a_temporary_file_and_a_rename(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    renames: list[tuple[str, str]] = []
    real_replace = os.replace

    def record(source: str, target: str) -> None:
        renames.append((os.path.basename(source), os.path.basename(target)))
        real_replace(source, target)

    monkeypatch.setattr(os, "replace", record)
    save_tree(WaitActionDefinition(name="w.json"), tmp_path / "w.json", BehaviorLibrary(tmp_path))
    assert len(renames) == 1 and renames[0][1] == "w.json" and renames[0][0].startswith(".w.json.")


def test_an_unchanged_file_is_not_rewritten(tmp_path: Path,
                                            monkeypatch: pytest.MonkeyPatch) -> None:
    library = BehaviorLibrary(tmp_path)
    root = WaitActionDefinition(name="w.json")
    save_tree(root, tmp_path / "w.json", library)
    monkeypatch.setattr(os, "replace", lambda *args: pytest.fail("rewrote an unchanged file"))
    assert save_tree(root, tmp_path / "w.json", library) == []


def test_saving_keeps_the_file_permissions(tmp_path: Path) -> None:
    path = tmp_path / "w.json"
    save_tree(WaitActionDefinition(name="w.json"), path, BehaviorLibrary(tmp_path))
    os.chmod(path, 0o644)
    save_tree(WaitActionDefinition(name="w.json", notes="edited"), path,
              BehaviorLibrary(tmp_path))
    assert stat.S_IMODE(path.stat().st_mode) == 0o644
