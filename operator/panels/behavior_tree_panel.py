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
from operator_ui.panels.wait_lines import WaitLine, wait_lines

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
LINE_COLOR = (170, 170, 245)
LANE_PX = 7
"""Spacing of the execute-after lines in the right margin [px]."""
SCROLLBAR_PX = 16
VIEW_MARGIN_ROWS = 5
"""Rows beyond those in view that are kept up to date each frame (a short scroll)."""


class BehaviorTreePanel(Panel):
    """A file-browser-like tree of the replica's nodes.

    Rows are rebuilt only when the visible structure changes; labels, colours and progress
    bars are updated in place every frame, for the rows scrolled into view. Row tags derive
    from node ids (``row-<id>``). A right click on a row opens its context menu (``RowMenu``).
    Each leaf whose ``executeAfterAction`` is not Previous gets a line in the right margin to
    the leaf it waits for (``wait_lines``), a dot at the waiting leaf; one that waits for
    nothing (Beginning) gets a ring alone. The lines are drawn on the window's own draw list
    from the rows' positions of the last frame, cut to the part of the rows scrolled into view.
    """

    tag = window_tags.BEHAVIOR_TREE
    title = "Behavior tree"

    def __init__(self, ui: Any) -> None:
        super().__init__(ui)
        self._structure: list[Row] = []
        self._drawn: dict[int, tuple[str, str, bool]] = {}
        self._bars: dict[int, float | None] = {}  # each leaf's progress as drawn
        self._saved_revisions: dict[int, int] | None = None
        self._themes: dict[tuple[int, int, int], int] = {}
        self._lines_key: tuple[Any, ...] = ()
        self._lines: list[WaitLine] = []
        self._lines_drawn: set[int] = set()
        self._view_first = 0  # the first row in view on the last frame
        self.menu = RowMenu(ui, self._hovered_row, self._delete)

    # ------------------------------------------------------------------ build

    def build_content(self) -> None:
        self._structure, self._drawn, self._bars, self._themes = [], {}, {}, {}
        self._lines_key, self._lines, self._lines_drawn = (), [], set()
        with dpg.group(horizontal=True, tag="tree-toolbar"):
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
        with dpg.child_window(tag="tree-rows", border=False):
            # only the rows scrolled into view are laid out and drawn: at 2000 rows the rest
            # cost the frame more than everything shown
            dpg.add_clipper(tag="tree-clip")
        dpg.add_draw_layer(tag="tree-margin")  # window coordinates: 0, 0 is the toolbar's corner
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
        dpg.delete_item("tree-clip", children_only=True)
        self._drawn, self._bars = {}, {}
        tree = self.ui.client.replica.tree
        for row in rows:
            state = tree.node(row.node_id)
            with dpg.group(horizontal=True, parent="tree-clip", tag=f"rowgroup-{row.node_id}"):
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
                dpg.delete_item("tree-clip", children_only=True)
                self._structure = []
            self._draw_lines([])
            return
        if self._saved_revisions is None and self.ui.client.synced():
            self.mark_saved()
        rows = visible_rows(tree, self.ui.view.collapsed)
        if rows != self._structure:
            self._build_rows(rows)
            self._structure = rows
            self._update_rows(rows)  # every row is new: none has been laid out yet
        else:
            self._update_rows(self._rows_in_view(rows))
        key = tuple(
            (row.node_id, getattr(tree.node(row.node_id).definition, "execute_after_action", ""))
            for row in rows
            if row.is_leaf
        )
        if key != self._lines_key:
            self._lines_key, self._lines = key, wait_lines(tree, rows)
        self._draw_lines(self._lines)

    def _update_rows(self, rows: list[Row]) -> None:
        """Bring these rows' labels, colours, selection and progress bars up to date."""
        tree = self.ui.client.replica.tree
        assert tree is not None
        leaves = {state.id: index for index, state in enumerate(tree.leaves())}
        next_index = self.ui.client.replica.control.next_execution_index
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
                # only a bar that changed is touched: at 2000 rows a call per leaf per frame
                # was most of this panel's time
                if row.node_id not in self._bars or self._bars[row.node_id] != fraction:
                    bar = f"progress-{row.node_id}"
                    dpg.configure_item(bar, show=fraction is not None)
                    if fraction is not None:
                        dpg.set_value(bar, fraction)
                    self._bars[row.node_id] = fraction

    def _rows_in_view(self, rows: list[Row]) -> list[Row]:
        """The rows the clipper drew on the last frame, and ``VIEW_MARGIN_ROWS`` either side.

        Rows scrolled out of view are not drawn, so they are not updated either (at 500 rows
        updating every row was most of this panel's frame); a row scrolled into view is
        brought up to date on its first frame. Nothing is in view while the panel is behind
        another tab or collapsed.
        """
        count = len(rows)

        def shown(index: int) -> bool:
            return bool(dpg.is_item_visible(f"row-{rows[index].node_id}"))

        first = min(self._view_first, count - 1)
        if not shown(first):  # scrolled further than the margin, or the panel came back
            in_view = [index for index in range(count) if shown(index)]
            if not in_view:
                return []
            first = in_view[0]
        while first > 0 and shown(first - 1):
            first -= 1
        last = first
        while last + 1 < count and shown(last + 1):
            last += 1
        self._view_first = first
        return rows[max(0, first - VIEW_MARGIN_ROWS) : last + VIEW_MARGIN_ROWS + 1]

    def _draw_lines(self, lines: list[WaitLine]) -> None:
        """Redraw the margin lines where the rows were laid out on the last frame."""
        dpg.delete_item("tree-margin", children_only=True)
        self._lines_drawn = set()
        if not lines or not dpg.get_item_state(self.tag).get("visible"):
            return
        origin_x, origin_y = dpg.get_item_rect_min("tree-toolbar")
        toolbar_x, toolbar_y = dpg.get_item_pos("tree-toolbar")
        rows_x, rows_y = dpg.get_item_pos("tree-rows")
        width, height = dpg.get_item_rect_size("tree-rows")
        top, bottom = rows_y - toolbar_y, rows_y - toolbar_y + height
        right = rows_x - toolbar_x + width - SCROLLBAR_PX

        def middle(node_id: int) -> tuple[float, bool]:
            tag = f"row-{node_id}"
            y = dpg.get_item_rect_min(tag)[1] - origin_y + dpg.get_item_rect_size(tag)[1] / 2
            return y, bool(dpg.is_item_visible(tag)) and top <= y <= bottom

        for line in lines:
            x = right - LANE_PX * (line.lane + 1)
            y_leaf, leaf_shown = middle(line.leaf_id)
            if line.end_row_id is None:
                if leaf_shown:
                    dpg.draw_circle((x, y_leaf), 3, color=LINE_COLOR, parent="tree-margin")
                    self._lines_drawn.add(line.leaf_id)
                continue
            y_end, end_shown = middle(line.end_row_id)
            if not (leaf_shown or end_shown or min(y_leaf, y_end) < top < max(y_leaf, y_end)):
                continue  # scrolled away (or a row of a part the panel does not show)
            clamp = lambda y: min(bottom, max(top, y))  # noqa: E731
            dpg.draw_line(
                (x, clamp(y_leaf)), (x, clamp(y_end)), color=LINE_COLOR, parent="tree-margin"
            )
            if leaf_shown:
                dpg.draw_circle(
                    (x, y_leaf), 2.5, color=LINE_COLOR, fill=LINE_COLOR, parent="tree-margin"
                )
            if end_shown:
                dpg.draw_line((x - 6, y_end), (x, y_end), color=LINE_COLOR, parent="tree-margin")
            self._lines_drawn.add(line.leaf_id)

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
        if tree is not None and self._structure:
            self._update_rows(self._structure)  # rows out of view too, as they will be drawn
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
        lines = []
        for line in self._lines if tree is not None else ():
            if line.leaf_id not in tree:
                continue
            lines.append(
                {
                    "leaf": tree.path_of(tree.node(line.leaf_id)),
                    "after": line.after,
                    "waits_for": None
                    if line.waited_id is None or line.waited_id not in tree
                    else tree.path_of(tree.node(line.waited_id)),
                    "ends_at": None
                    if line.end_row_id is None or line.end_row_id not in tree
                    else tree.path_of(tree.node(line.end_row_id)),
                    "lane": line.lane,
                    "drawn": line.leaf_id in self._lines_drawn,
                }
            )
        return {
            "waiting": tree is None,
            "rows": rows,
            "wait_lines": lines,
            "menu": self.menu.state(),
        }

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
