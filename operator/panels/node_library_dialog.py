"""The node library: the twenty node types (doc as tooltip) and the library's files to insert."""

from __future__ import annotations

import json
from typing import Any

import dearpygui.dearpygui as dpg
from operator_ui.app.app_context import AppContext

from behaviors.io.behavior_file_loader import BehaviorFileLoader
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.registry.node_registry import by_json_type, node_types

DIALOG = "node-library"
GROUPS = (("control", "Control nodes"), ("scene", "Scene and reasoning"), ("motion", "Actions"))


def type_doc(definition_class: type[NodeDefinition]) -> str:
    """The first paragraph of a node type's docstring."""
    return (definition_class.__doc__ or definition_class.json_type).strip().split("\n\n")[0]


def file_notes(library_root: Any, name: str) -> str:
    """The root notes of a library file, for its tooltip ("" when unreadable)."""
    try:
        return str(json.loads((library_root / name).read_text(encoding="utf-8")).get("notes", ""))
    except (OSError, ValueError, AttributeError):
        return ""


class NodeLibraryDialog:
    """A modal listing node types by group and the library's behavior files.

    Picking one inserts it before, after or inside the selected node (the tree panel's choice)
    through the editor; a file goes in as a subtree that saves back to its own file.
    """

    def __init__(self, ui: AppContext) -> None:
        self.ui = ui

    def build(self) -> None:
        """Make the (hidden) dialog."""
        with dpg.window(
            label="Node library",
            tag=DIALOG,
            modal=True,
            show=False,
            width=520,
            height=560,
            on_close=lambda: setattr(self.ui.view, "library_open", False),
        ):
            dpg.add_text("", tag="node-library-where")
            for group, title in GROUPS:
                with dpg.collapsing_header(label=title, default_open=True):
                    for row in node_types():
                        if f".{group}." not in row.definition_class.__module__:
                            continue
                        button = dpg.add_button(
                            label=row.json_type.removesuffix("Definition"),
                            user_data=row.json_type,
                            callback=self._insert_type,
                            tag=f"library-type-{row.json_type}",
                        )
                        with dpg.tooltip(button):
                            dpg.add_text(type_doc(row.definition_class), wrap=400)
            with dpg.collapsing_header(label="Library files (as subtrees)", default_open=True):
                for name in self.ui.library.files():
                    button = dpg.add_button(label=name, user_data=name, callback=self._insert_file)
                    with dpg.tooltip(button):
                        dpg.add_text(file_notes(self.ui.library.root, name) or name, wrap=400)
            dpg.add_button(label="Close", callback=self._close)

    def draw(self) -> None:
        """Show or hide the dialog as the view says."""
        shown = dpg.get_item_configuration(DIALOG)["show"]
        if self.ui.view.library_open != shown:
            dpg.configure_item(DIALOG, show=self.ui.view.library_open)
        if self.ui.view.library_open:
            selected = self.ui.selected()
            dpg.set_value(
                "node-library-where",
                f"insert {self.ui.view.insert_where} "
                f"'{selected.name if selected else '(nothing selected)'}'",
            )

    def _close(self) -> None:
        self.ui.view.library_open = False

    def _insert(self, make: Any, what: str) -> None:
        selected = self.ui.selected()
        if selected is None:
            self.ui.view.say("select a node first", is_error=True)
            return

        def insert() -> None:
            state = self.ui.editor.insert(make(), selected.id, self.ui.view.insert_where)
            self.ui.view.selected_id = state.id

        self.ui.act(insert, f"inserted {what} {self.ui.view.insert_where} '{selected.name}'")
        self.ui.view.library_open = False

    def _insert_type(self, sender: int | str, app_data: Any, json_type: str) -> None:
        row = by_json_type(json_type)
        self._insert(
            lambda: row.definition_class(name=json_type.removesuffix("Definition")), json_type
        )

    def _insert_file(self, sender: int | str, app_data: Any, name: str) -> None:
        self._insert(lambda: BehaviorFileLoader(self.ui.library).load(name).root, name)
