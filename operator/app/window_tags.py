"""Fixed integer tags of the app's windows: the layout file names windows by them (``###N``)."""

from __future__ import annotations

import dearpygui.dearpygui as dpg

BEHAVIOR_TREE = 101
INSPECTOR = 102
EXECUTION = 103
LOGS = 104
SYSTEM = 105
PLOTS = 106
SCENE = 107
CAMERA = 108
TWIN = 109
TIMELINE = 110
"""Windows; the committed seed layout (``default_layout.ini``) docks each by these numbers."""

MENU_BAR = 90
"""The viewport's menu bar (not a window, not in the layout)."""


def reserve() -> None:
    """Take the fixed tags out of Dear PyGui's automatic numbering (call right after
    ``create_context``): an item created without a tag gets the next free-looking number, which
    can be a window's fixed tag, and then the tag looks up that item instead of the window."""
    highest = max(BEHAVIOR_TREE, INSPECTOR, EXECUTION, LOGS, SYSTEM, PLOTS, SCENE, CAMERA, TWIN,
                  TIMELINE, MENU_BAR)
    while dpg.generate_uuid() <= highest:
        pass
