"""Fixed integer tags of the app's windows: the layout file names windows by them (``###N``)."""

from __future__ import annotations

BEHAVIOR_TREE = 101
INSPECTOR = 102
EXECUTION = 103
LOGS = 104
SYSTEM = 105
PLOTS = 106
SCENE = 107
CAMERA = 108
TWIN = 109
"""Windows; the committed seed layout (``default_layout.ini``) docks each by these numbers."""

MENU_BAR = 90
"""The viewport's menu bar (not a window, not in the layout)."""
