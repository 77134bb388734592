"""The logs panel: node log messages, refused commands and controller mode changes, newest last."""

from __future__ import annotations

from typing import Any

import dearpygui.dearpygui as dpg
from operator_ui.app import window_tags
from operator_ui.panels.panel import Panel

SHOWN_LINES = 200
LEVEL_COLORS = {
    "DEBUG": (150, 150, 150),
    "INFO": (220, 220, 220),
    "WARN": (250, 200, 70),
    "ERROR": (255, 100, 100),
}


def log_lines(ui: Any) -> list[tuple[str, str]]:
    """(level, text) of every node's recent log (robot time) and the controller's events."""
    lines: list[tuple[float, str, str]] = []
    tree = ui.client.replica.tree
    for state in tree or ():
        for entry in state.values()["recentLogMessages"]:
            lines.append(
                (
                    entry["timeS"],
                    entry["level"],
                    f"{entry['timeS']:9.2f} s  {state.name}: {entry['message']}",
                )
            )
    lines.sort(key=lambda line: line[0])
    events = [
        ("WARN", f"{local_s:9.2f} s (local)  {source}: {text}")
        for local_s, source, text in ui.inbox.events
    ]
    return [(level, text) for _time, level, text in lines][-SHOWN_LINES:] + events[-SHOWN_LINES:]


class LogsPanel(Panel):
    """Every node's recent log messages and the controller's refusals and mode changes."""

    tag = window_tags.LOGS
    title = "Logs"
    draws_while_hidden = False

    def build_content(self) -> None:
        self._shown: list[tuple[str, str]] = []
        dpg.add_child_window(tag="logs-lines", border=False)

    def draw(self) -> None:
        lines = log_lines(self.ui)
        if lines == self._shown:
            return
        dpg.delete_item("logs-lines", children_only=True)
        for level, text in lines:
            dpg.add_text(text, parent="logs-lines", color=LEVEL_COLORS.get(level, (220, 220, 220)))
        if not lines:
            dpg.add_text("(no log messages yet)", parent="logs-lines")
        self._shown = lines

    def state(self) -> dict[str, Any]:
        return {"lines": [text for _level, text in self._shown]}
