"""The menu bar: save, load, undo/redo, panels, reset layout; the connection always on the right."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import dearpygui.dearpygui as dpg
from operator_ui.app import window_tags
from operator_ui.app.app_context import AppContext
from operator_ui.app.connection_status import connection_status
from operator_ui.app.link_standing import link_standing
from operator_ui.editing.tree_saving import save_replica_tree
from operator_ui.panels.panel import Panel

from behaviors.io.behavior_file_loader import BehaviorFileLoader

ERROR_COLOR = (255, 110, 110)
OK_COLOR = (160, 220, 160)
STATE_COLORS = {
    "waiting for robot": (250, 200, 70),
    "syncing": (250, 200, 70),
    "connected": (110, 220, 110),
    "robot lost": (255, 100, 100),
}


class MenuBar:
    """The viewport's menu bar.

    Args:
        ui: the app context.
        panels: the dockable panels (for the View menu).
        on_saved: called after a save (the tree panel clears its unsaved marks).
    """

    def __init__(self, ui: AppContext, panels: Sequence[Panel], on_saved: Any) -> None:
        self.ui = ui
        self.panels = panels
        self.on_saved = on_saved

    def build(self) -> None:
        """Make the menu bar, its dialogs and its shortcuts."""
        with dpg.viewport_menu_bar(tag=window_tags.MENU_BAR):
            with dpg.menu(label="File"):
                dpg.add_menu_item(label="Save all", shortcut="Ctrl+S", callback=self.save)
                dpg.add_menu_item(label="Save as...", callback=lambda: self._show("save-as"))
                dpg.add_menu_item(label="Load tree...", callback=lambda: self._show("load-tree"))
                dpg.add_menu_item(label="Quit", callback=self._quit)
            with dpg.menu(label="Edit"):
                dpg.add_menu_item(label="Undo", shortcut="Ctrl+Z", callback=self.undo)
                dpg.add_menu_item(label="Redo", shortcut="Ctrl+Y", callback=self.redo)
            with dpg.menu(label="View"):
                for panel in self.panels:
                    dpg.add_menu_item(
                        label=panel.title,
                        check=True,
                        default_value=True,
                        tag=f"view-{panel.tag}",
                        user_data=panel.tag,
                        callback=self._show_panel,
                    )
                dpg.add_separator()
                dpg.add_menu_item(label="Reset layout", callback=self._reset_layout)
            dpg.add_text("", tag="menu-connection")
            dpg.add_text("", tag="menu-link", color=ERROR_COLOR)
            dpg.add_text("", tag="menu-replicas")
            dpg.add_text("", tag="menu-message")
        with dpg.window(label="Save as", tag="save-as", modal=True, show=False, width=420):
            dpg.add_input_text(label="library name", hint="door/MyDoor.json", tag="save-as-name")
            dpg.add_button(label="Save", callback=self._save_as)
        with dpg.window(
            label="Load tree", tag="load-tree", modal=True, show=False, width=420, height=400
        ):
            dpg.add_text("replaces the robot's whole tree")
            for name in self.ui.library.files():
                dpg.add_button(label=name, user_data=name, callback=self._load_tree)
        with dpg.handler_registry():
            dpg.add_key_press_handler(dpg.mvKey_S, callback=self._shortcut, user_data=self.save)
            dpg.add_key_press_handler(dpg.mvKey_Z, callback=self._shortcut, user_data=self.undo)
            dpg.add_key_press_handler(dpg.mvKey_Y, callback=self._shortcut, user_data=self.redo)

    def draw(self) -> None:
        """Connection state, replica counts and the latest message."""
        status = connection_status(self.ui.client, self.ui.monotonic())
        dpg.set_value("menu-connection", "   " + status.text())
        dpg.configure_item("menu-connection", color=STATE_COLORS[status.state])
        standing = link_standing(self.ui.client)
        dpg.set_value("menu-link", f"  {standing.text()}" if standing.text() else "")
        dpg.set_value(
            "menu-replicas",
            f"  | operators {status.operators + 1}, lost {status.messages_lost}, "
            f"rejected {status.messages_rejected}",
        )
        view = self.ui.view
        dpg.set_value("menu-message", f"  | {view.message}" if view.message else "")
        dpg.configure_item("menu-message", color=ERROR_COLOR if view.message_is_error else OK_COLOR)
        for panel in self.panels:
            shown = panel.shown()
            if dpg.get_value(f"view-{panel.tag}") != shown:
                dpg.set_value(f"view-{panel.tag}", shown)

    def state(self) -> dict[str, Any]:
        """The menu bar as shown."""
        return {
            "connection": dpg.get_value("menu-connection").strip(),
            "link": dpg.get_value("menu-link").strip(),
            "replicas": dpg.get_value("menu-replicas").strip(" |"),
            "message": dpg.get_value("menu-message").strip(" |"),
        }

    # ------------------------------------------------------------------ actions

    def save(self, name: str | None = None) -> None:
        """Save the tree to its files (or under ``name``), and report what the files say."""

        def run() -> None:
            changed, problems = save_replica_tree(self.ui.client.replica, self.ui.library, name)
            self.on_saved()
            errors = [problem for problem in problems if problem.is_error]
            if errors:
                self.ui.view.say(f"saved, but the files do not load: {errors[0]}", is_error=True)
            else:
                self.ui.view.say(f"saved {len(changed)} changed file(s)")

        self.ui.act(run)

    def undo(self) -> None:
        """Undo this operator's latest edit."""
        self.ui.act(self.ui.editor.undo, "undone")

    def redo(self) -> None:
        """Redo the latest undone edit."""
        self.ui.act(self.ui.editor.redo, "redone")

    def _shortcut(self, sender: int | str, key: int, action: Any) -> None:
        if dpg.is_key_down(dpg.mvKey_LControl) or dpg.is_key_down(dpg.mvKey_RControl):
            if not dpg.is_any_item_active():
                action()

    def _save_as(self) -> None:
        name = str(dpg.get_value("save-as-name")).strip()
        dpg.configure_item("save-as", show=False)
        tree = self.ui.client.replica.tree
        if tree is None:
            self.ui.view.say("there is no tree to save yet", is_error=True)
            return
        if name.endswith(".json"):
            self.ui.act(lambda: self.ui.editor.rename(tree.root.id, name))
        self.save(name)

    def _load_tree(self, sender: int | str, app_data: Any, name: str) -> None:
        dpg.configure_item("load-tree", show=False)

        def load() -> None:
            self.ui.client.replace_root(BehaviorFileLoader(self.ui.library).load(name).root)
            self.ui.view.selected_id = 0
            self.on_saved()

        self.ui.act(load, f"loaded {name}")

    def _show(self, tag: str) -> None:
        dpg.configure_item(tag, show=True)

    def _show_panel(self, sender: int | str, shown: bool, tag: int) -> None:
        dpg.configure_item(tag, show=shown)

    def _reset_layout(self) -> None:
        self.ui.view.reset_layout_requested = True

    def _quit(self) -> None:
        self.ui.view.quit_requested = True
