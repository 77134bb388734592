"""The behavior tree panel's keyboard: which key does what, as plain data."""

from __future__ import annotations

import dearpygui.dearpygui as dpg

SELECT_PREVIOUS, SELECT_NEXT = "select previous", "select next"
MOVE_UP, MOVE_DOWN, INDENT, OUTDENT = "move up", "move down", "indent", "outdent"
DELETE = "delete"

KEYS = {
    (dpg.mvKey_Up, False): SELECT_PREVIOUS,
    (dpg.mvKey_Down, False): SELECT_NEXT,
    (dpg.mvKey_Up, True): MOVE_UP,
    (dpg.mvKey_Down, True): MOVE_DOWN,
    (dpg.mvKey_Right, True): INDENT,
    (dpg.mvKey_Left, True): OUTDENT,
    (dpg.mvKey_Delete, False): DELETE,
}
"""(key, with Ctrl) -> action, while the behavior tree panel has focus."""

HELP = (
    "Up/Down select; Ctrl+Up/Down move; Ctrl+Right indent under the previous control node; "
    "Ctrl+Left outdent; Delete deletes; drag a row onto the top or bottom half of another to "
    "move it before or after (onto the middle of a control node: inside)"
)
