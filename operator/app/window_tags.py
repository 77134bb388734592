"""Fixed integer tags of the app's windows; the layout file names each window by its tag.

Dear PyGui names a window for its layout by its integer id (``[Window][###<id>]``), so each
window needs a fixed integer tag. Dear PyGui numbers its own items upwards from about 20 and
does not skip numbers in use, so a small fixed tag is soon given to another item as well (the
window then misbehaves, e.g. reads as hidden); these tags start far beyond any count of items.
"""

from __future__ import annotations

BASE = 10**12

BEHAVIOR_TREE = BASE + 101
INSPECTOR = BASE + 102
EXECUTION = BASE + 103
LOGS = BASE + 104
SYSTEM = BASE + 105
PLOTS = BASE + 106
SCENE = BASE + 107
CAMERA = BASE + 108
TWIN = BASE + 109
TELEOP = BASE + 110
TIMELINE = BASE + 111
"""Windows; the committed seed layout (``default_layout.ini``) docks each by these numbers."""

MENU_BAR = "menu-bar"
"""The viewport's menu bar (not a window, not in the layout)."""

