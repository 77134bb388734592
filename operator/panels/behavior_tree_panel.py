"""The behavior tree panel: one row per node with its status; select, insert, delete, move."""

from __future__ import annotations

from typing import Any

import dearpygui.dearpygui as dpg
from operator_ui.app import window_tags
from operator_ui.editing.tree_editor import AFTER, BEFORE, INSIDE
from operator_ui.panels import tree_keys
from operator_ui.panels.panel import Panel
from operator_ui.panels.row_menu import RowMenu
from operator_ui.panels.tree_rows import (
    EXECUTING,
    FAILED,
    Row,
    progress,
    row_label,
    row_status,
    visible_rows,
)

from behaviors.nodes.base.node_state import NodeState

INDENT_PX = 18
FLASH_PERIOD_S = 0.5
STATUS_COLORS = {
    "next": (90, 230, 90),
    "executing": (90, 200, 255),
    "failed": (255, 80, 80),
    "succeeded": (150, 190, 150),
    "pending": (225, 225, 225),
    "inactive": (110, 110, 110),
    "control": (235, 215, 160),
}
FLASH_COLORS = {"executing": (40, 110, 160), "failed": (140, 40, 40)}


class BehaviorTreePanel(Panel):
    """A file-browser-like tree of the replica's nodes.

    Rows are rebuilt only when the visible structure changes; labels, colours and progress
    bars are updated in place every frame. Row tags derive from node ids (``row-<id>``). A
    right click on a row opens its context menu (``RowMenu``).
    """

    tag = window_tags.BEHAVIOR_TREE
    title = "Behavior tree"

    def __init__(self, ui: Any) -> None:
        super().__init__(ui)
        self._structure: list[Row] = []
        self._drawn: dict[int, tuple[str, str, bool]] = {}
        self._saved_revisions: dict[int, int] | None = None
        self._themes: dict[tuple[int, int, int], int] = {}
        self.menu = RowMenu(ui, self._hovered_row, self._delete)

    # ------------------------------------------------------------------ build

    def build_content(self) -> None:
        self._structure, self._drawn, self._themes = [], {}, {}
        with dpg.group(horizontal=True):
            dpg.add_button(label="Insert...", callback=self._open_library)
            dpg.add_combo(
                [BEFORE, AFTER, INSIDE],
                default_value=self.ui.view.insert_where,
                width=70,
                tag="tree-where",
                callback=lambda _s, value: setattr(self.ui.view, "insert_where", value),
            )
            dpg.add_button(label="Delete", callback=lambda: self._on_selected(self._delete))
            dpg.add_button(label="Up", callback=lambda: self._on_selected(self.ui.editor.move_up))
            dpg.add_button(
                label="Down", callback=lambda: self._on_selected(self.ui.editor.move_down)
            )
            dpg.add_button(
                label="Indent", callback=lambda: self._on_selected(self.ui.editor.indent)
            )
            dpg.add_button(
                label="Outdent", callback=lambda: self._on_selected(self.ui.editor.outdent)
            )
        with dpg.group(horizontal=True):
            dpg.add_input_text(
                hint="new name, Enter renames the selection",
                width=300,
                on_enter=True,
                tag="tree-rename",
                callback=lambda _s, name: self._on_selected(
                    lambda node_id: self.ui.editor.rename(node_id, name)
                ),
            )
        dpg.add_text("waiting for robot", tag="tree-placeholder")
        with dpg.tooltip("tree-placeholder"):
            dpg.add_text(tree_keys.HELP, wrap=400)
        dpg.add_child_window(tag="tree-rows", border=False)
        with dpg.handler_registry():
            dpg.add_key_press_handler(callback=self._key)
        self.menu.build()

    def _theme(self, color: tuple[int, int, int]) -> int:
        theme = self._themes.get(color)
        if theme is None:
            with dpg.theme() as theme:
                with dpg.theme_component(dpg.mvAll):
                    dpg.add_theme_color(dpg.mvThemeCol_Text, color)
            self._themes[color] = theme
        return theme

    def _build_rows(self, rows: list[Row]) -> None:
        dpg.delete_item("tree-rows", children_only=True)
        self._drawn = {}
        tree = self.ui.client.replica.tree
        for row in rows:
            state = tree.node(row.node_id)
            with dpg.group(horizontal=True, parent="tree-rows", tag=f"rowgroup-{row.node_id}"):
                dpg.add_spacer(width=row.depth * INDENT_PX)
                if row.has_children:
                    dpg.add_button(
                        label=">" if row.node_id in self.ui.view.collapsed else "v",
                        small=True,
                        user_data=row.node_id,
                        callback=self._toggle,
                    )
                elif row.is_leaf:
                    dpg.add_button(
                        label="->",
                        small=True,
                        tag=f"arrow-{row.node_id}",
                        user_data=row.node_id,
                        callback=self._set_next,
                    )
                    with dpg.tooltip(f"arrow-{row.node_id}"):
                        dpg.add_text("make this leaf the next to execute")
                else:
                    dpg.add_spacer(width=INDENT_PX)
                selectable = dpg.add_selectable(
                    label=state.name,
                    tag=f"row-{row.node_id}",
                    user_data=row.node_id,
                    callback=self._select,
                    drop_callback=self._dropped,
                    payload_type="behavior-node",
                    span_columns=False,
                    width=0,
                )
                with dpg.drag_payload(
                    parent=selectable, drag_data=row.node_id, payload_type="behavior-node"
                ):
                    dpg.add_text(f"move {state.name}")
                if row.is_leaf:
                    dpg.add_progress_bar(
                        tag=f"progress-{row.node_id}", width=80, show=False, default_value=0.0
                    )

    # ------------------------------------------------------------------ draw

    def draw(self) -> None:
        replica = self.ui.client.replica
        tree = replica.tree
        dpg.configure_item("tree-placeholder", show=tree is None)
        if tree is None:
            if self._structure:
                dpg.delete_item("tree-rows", children_only=True)
                self._structure = []
            return
        if self._saved_revisions is None and self.ui.client.synced():
            self.mark_saved()
        rows = visible_rows(tree, self.ui.view.collapsed)
        if rows != self._structure:
            self._build_rows(rows)
            self._structure = rows
        leaves = {state.id: index for index, state in enumerate(tree.leaves())}
        next_index = replica.control.next_execution_index
        flash = int(self.ui.monotonic() / FLASH_PERIOD_S) % 2 == 1
        selected = self.ui.view.selected_id
        for row in rows:
            state = tree.node(row.node_id)
            status = row_status(state, leaves.get(row.node_id), next_index)
            label = row_label(state, self._unsaved(state))
            drawn = (
                label,
                status + ("~" if flash and status in (EXECUTING, FAILED) else ""),
                row.node_id == selected,
            )
            tag = f"row-{row.node_id}"
            if self._drawn.get(row.node_id) != drawn:
                dpg.configure_item(tag, label=label)
                dpg.set_value(tag, row.node_id == selected)
                color = FLASH_COLORS[status] if drawn[1].endswith("~") else STATUS_COLORS[status]
                dpg.bind_item_theme(tag, self._theme(color))
                self._drawn[row.node_id] = drawn
            if row.is_leaf:
                fraction = progress(state)
                bar = f"progress-{row.node_id}"
                dpg.configure_item(bar, show=fraction is not None)
                if fraction is not None:
                    dpg.set_value(bar, fraction)

    def _unsaved(self, state: NodeState) -> bool:
        saved = self._saved_revisions
        return saved is not None and saved.get(state.id) != state.definition.revision

    def mark_saved(self) -> None:
        """Take the current tree as what is on disk (at start, and after each save)."""
        tree = self.ui.client.replica.tree
        self._saved_revisions = (
            {state.id: state.definition.revision for state in tree} if tree else {}
        )

    def state(self) -> dict[str, Any]:
        tree = self.ui.client.replica.tree
        rows = []
        for row in self._structure:
            if tree is None or row.node_id not in tree:
                continue
            state = tree.node(row.node_id)
            drawn = self._drawn.get(row.node_id, ("", "", False))
            bar = f"progress-{row.node_id}"
            rows.append(
                {
                    "path": tree.path_of(state),
                    "type": state.definition.json_type,
                    "label": dpg.get_item_label(f"row-{row.node_id}"),
                    "status": drawn[1].rstrip("~"),
                    "selected": drawn[2],
                    "depth": row.depth,
                    "progress": dpg.get_value(bar)
                    if row.is_leaf and dpg.get_item_configuration(bar)["show"]
                    else None,
                }
            )
        return {"waiting": tree is None, "rows": rows, "menu": self.menu.state()}

    # ------------------------------------------------------------------ callbacks

    def _hovered_row(self) -> int | None:
        return next(
            (row.node_id for row in self._structure if dpg.is_item_hovered(f"row-{row.node_id}")),
            None,
        )

    def _select(self, sender: int | str, app_data: Any, node_id: int) -> None:
        self.ui.view.selected_id = node_id
        self._drawn.pop(node_id, None)

    def _toggle(self, sender: int | str, app_data: Any, node_id: int) -> None:
        self.ui.view.collapsed ^= {node_id}

    def _set_next(self, sender: int | str, app_data: Any, node_id: int) -> None:
        tree = self.ui.client.replica.tree
        if tree is None or node_id not in tree:
            return
        index = tree.leaves().index(tree.node(node_id))
        self.ui.act(lambda: self.ui.write_field(0, "nextExecutionIndex", index))

    def _dropped(self, sender: int | str, dragged_id: int, target_id: int) -> None:
        if dragged_id == target_id:
            return
        top_y = dpg.get_item_rect_min(sender)[1]
        height = max(1.0, dpg.get_item_rect_size(sender)[1])
        fraction = (dpg.get_mouse_pos(local=False)[1] - top_y) / height
        tree = self.ui.client.replica.tree
        is_leaf = tree is not None and target_id in tree and tree.node(target_id).definition.is_leaf
        where = (
            BEFORE
            if fraction < (0.5 if is_leaf else 0.3)
            else AFTER
            if is_leaf or fraction > 0.7
            else INSIDE
        )
        self.ui.act(lambda: self.ui.editor.move(dragged_id, target_id, where))

    def _on_selected(self, action: Any) -> None:
        node = self.ui.selected()
        if node is None:
            self.ui.view.say("select a node first", is_error=True)
            return
        self.ui.act(lambda: action(node.id))

    def _open_library(self) -> None:
        if self.ui.selected() is None:
            self.ui.view.say("select the node to insert next to first", is_error=True)
            return
        self.ui.view.library_open = True

    def _delete(self, node_id: int) -> None:
        self.ui.editor.delete(node_id)
        self.ui.view.selected_id = 0

    def _key(self, sender: int | str, key: int) -> None:
        if not dpg.is_item_focused(self.tag) or dpg.is_any_item_active():
            return
        ctrl = dpg.is_key_down(dpg.mvKey_LControl) or dpg.is_key_down(dpg.mvKey_RControl)
        action = tree_keys.KEYS.get((key, ctrl))
        if action is None:
            return
        if action in (tree_keys.SELECT_PREVIOUS, tree_keys.SELECT_NEXT):
            ids = [row.node_id for row in self._structure]
            if not ids:
                return
            step = -1 if action == tree_keys.SELECT_PREVIOUS else 1
            current = self.ui.view.selected_id
            index = ids.index(current) + step if current in ids else 0
            self.ui.view.selected_id = ids[max(0, min(len(ids) - 1, index))]
            return
        editor = self.ui.editor
        operation = {
            tree_keys.MOVE_UP: editor.move_up,
            tree_keys.MOVE_DOWN: editor.move_down,
            tree_keys.INDENT: editor.indent,
            tree_keys.OUTDENT: editor.outdent,
            tree_keys.DELETE: self._delete,
        }[action]
        self._on_selected(operation)
