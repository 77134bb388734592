"""The default layout docks every panel, and layout files are replaced atomically."""

from __future__ import annotations

from pathlib import Path

from operator_ui.app import window_tags
from operator_ui.app.layout_files import DEFAULT_LAYOUT, LayoutFiles

WINDOWS = [value for name, value in vars(window_tags).items() if name.isupper() and name != "BASE"]


def test_the_default_layout_docks_every_window_and_nothing_else() -> None:
    text = DEFAULT_LAYOUT.read_text()
    sections = [part for part in text.split("\n\n") if part.startswith("[Window][###")]
    docked = {int(part.split("###")[1].split("]")[0]) for part in sections if "DockId=" in part}
    assert docked == {tag for tag in WINDOWS if isinstance(tag, int)}
    assert "Debug##Default" not in text  # a layout written back by Dear PyGui, not the seed


def test_a_missing_user_layout_starts_from_the_default_and_reset_restores_it(
    tmp_path: Path,
) -> None:
    files = LayoutFiles(tmp_path / "config" / "layout.ini")
    assert files.prepare().read_text() == DEFAULT_LAYOUT.read_text() and files.fresh
    files.save(lambda path: Path(path).write_text("[Window][###1]\n"))
    assert files.path.read_text() == "[Window][###1]\n"
    assert not LayoutFiles(files.path).prepare() == "" and not LayoutFiles(files.path).fresh
    files.reset()
    assert files.path.read_text() == DEFAULT_LAYOUT.read_text()
    assert [path.name for path in files.path.parent.iterdir()] == ["layout.ini"]
