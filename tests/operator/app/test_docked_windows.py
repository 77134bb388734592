"""Which windows are docked in the dock space, from ImGui's init file text."""

from __future__ import annotations

from operator_ui.app import window_tags
from operator_ui.app.docked_windows import docked_windows
from operator_ui.app.layout_files import DEFAULT_LAYOUT

FLOATING = f"""
[Window][###{window_tags.TWIN}]
Pos=100,100
Size=400,300
Collapsed=0

[Window][###{window_tags.CAMERA}]
Pos=600,100
Size=400,300
Collapsed=0
DockId=0x000000AA,0

[Window][###{window_tags.LOGS}]
Pos=600,100
Size=400,300
Collapsed=0
DockId=0x000000AA,1

[Window][###{window_tags.PLOTS}]
Pos=0,19
Size=400,881
Collapsed=0
DockId=0x00000002,0

[Docking][Data]
DockSpace     ID=0x08BD597D Window=0x1BBC0F80 Pos=0,19 Size=1600,881 Split=X
  DockNode    ID=0x00000002 Parent=0x08BD597D SizeRef=400,881
  DockNode    ID=0x00000003 Parent=0x08BD597D SizeRef=1198,881 CentralNode=1
DockNode      ID=0x000000AA Pos=600,100 Size=400,300 Selected=0x12345678
"""


def test_every_window_of_the_default_layout_is_docked() -> None:
    tags = [getattr(window_tags, name) for name in dir(window_tags) if name.isupper()]
    windows = {tag for tag in tags if isinstance(tag, int) and tag > window_tags.BASE}
    assert docked_windows(DEFAULT_LAYOUT.read_text()) == windows


def test_floating_windows_and_floating_dock_nodes_are_not_docked() -> None:
    assert docked_windows(FLOATING) == {window_tags.PLOTS}


def test_a_layout_without_docking_data_docks_nothing() -> None:
    assert docked_windows("[Window][###7]\nDockId=0x00000002,0\n") == set()
