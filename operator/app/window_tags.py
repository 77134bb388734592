"""Fixed tags of the app's windows; the layout file names each window by its tag (``###101``).

The tags are string aliases, not integers: Dear PyGui numbers its own items upwards from about
20 without skipping numbers in use, so a fixed integer tag is soon given to another item too
(the window then misbehaves, e.g. reads as hidden).
"""

from __future__ import annotations

BEHAVIOR_TREE = "101"
INSPECTOR = "102"
EXECUTION = "103"
LOGS = "104"
SYSTEM = "105"
PLOTS = "106"
SCENE = "107"
CAMERA = "108"
TWIN = "109"
"""Windows; the committed seed layout (``default_layout.ini``) docks each by these names."""

MENU_BAR = "menu-bar"
"""The viewport's menu bar (not a window, not in the layout)."""
