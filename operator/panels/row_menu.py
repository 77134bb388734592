"""The behavior tree rows' context menu (right click): rename, insert, move, delete."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import dearpygui.dearpygui as dpg
from operator_ui.app.app_context import AppContext
from operator_ui.editing.tree_editor import AFTER, BEFORE, INSIDE

MENU = "row-menu"


class RowMenu:
    """One popup for every row, opened at the mouse on the row under it.

    Each entry calls the same editor methods as the panel's buttons and keys, on the row the
    menu was opened on (which it also selects). *Insert* opens the node library (control
    nodes, actions and the library's files) to insert before, after or inside that row. RDX's
    *duplicate* and *move to* are not offered.

    Args:
        ui: the app context.
        hovered_row: the node id of the row under the mouse, or None.
        delete: deletes a node as the panel does (and clears the selection).
    """

    def __init__(
        self,
        ui: AppContext,
        hovered_row: Callable[[], int | None],
        delete: Callable[[int], None],
    ) -> None:
        self.ui = ui
        self.hovered_row = hovered_row
        self.delete = delete
        self.node_id: int | None = None

    def build(self) -> None:
        """Make the (hidden) popup and the right-click handler."""
        editor = self.ui.editor
        with dpg.window(tag=MENU, popup=True, show=False, no_title_bar=True, autosize=True):
            dpg.add_text("", tag=f"{MENU}-title")
            dpg.add_input_text(
                tag=f"{MENU}-rename",
                hint="new name, Enter renames",
                width=240,
                on_enter=True,
                callback=self._rename,
            )
            for where in (BEFORE, AFTER, INSIDE):
                dpg.add_menu_item(
                    label=f"Insert {where}...",
                    tag=f"{MENU}-insert-{where}",
                    user_data=where,
                    callback=self._insert,
                )
            for label, action in (
                ("Move up", editor.move_up),
                ("Move down", editor.move_down),
                ("Indent", editor.indent),
                ("Outdent", editor.outdent),
                ("Delete", self.delete),
            ):
                dpg.add_menu_item(
                    label=label,
                    tag=f"{MENU}-{label.lower().replace(' ', '-')}",
                    user_data=action,
                    callback=lambda _s, _a, chosen: self._act(chosen),
                )
        with dpg.handler_registry():
            dpg.add_mouse_click_handler(button=dpg.mvMouseButton_Right, callback=self._clicked)

    def open(self, node_id: int) -> None:
        """Select a row and show the menu for it at the mouse."""
        tree = self.ui.client.replica.tree
        if tree is None or node_id not in tree:
            return
        state = tree.node(node_id)
        self.node_id = node_id
        self.ui.view.selected_id = node_id
        dpg.set_value(
            f"{MENU}-title",
            f"{state.definition.json_type.removesuffix('Definition')}  {state.name}",
        )
        dpg.set_value(f"{MENU}-rename", state.name)
        dpg.set_item_pos(MENU, dpg.get_mouse_pos(local=False))
        dpg.configure_item(MENU, show=True)

    def shown(self) -> bool:
        """Whether the menu is open."""
        return bool(dpg.get_item_configuration(MENU)["show"])

    def state(self) -> dict[str, Any]:
        """For ``state.json``: whether it is open, on which row."""
        tree = self.ui.client.replica.tree
        on = self.node_id if self.shown() and tree is not None and self.node_id in tree else None
        return {"shown": on is not None, "path": tree.path_of(tree.node(on)) if on else None}

    def _clicked(self, sender: int | str, app_data: Any) -> None:
        node_id = self.hovered_row()
        if node_id is not None:
            self.open(node_id)

    def _close(self) -> None:
        dpg.configure_item(MENU, show=False)

    def _act(self, action: Callable[[int], Any]) -> None:
        node_id = self.node_id
        self._close()
        if node_id is not None:
            self.ui.act(lambda: action(node_id))

    def _rename(self, sender: int | str, name: str, *_: Any) -> None:
        self._act(lambda node_id: self.ui.editor.rename(node_id, name))

    def _insert(self, sender: int | str, app_data: Any, where: str) -> None:
        self._close()
        if self.node_id is None:
            return
        self.ui.view.selected_id = self.node_id
        self.ui.view.insert_where = where
        dpg.set_value("tree-where", where)
        self.ui.view.library_open = True
