"""The system panel: every process's heartbeat, alive, stale or gone, with its age."""

from __future__ import annotations

from typing import Any

import dearpygui.dearpygui as dpg
from operator_ui.app import window_tags
from operator_ui.panels.panel import Panel

STALE_S = 1.5
"""Three missed heartbeats at 2 Hz."""
GONE_S = 5.0
HEALTH = {0: "ok", 1: "degraded", 2: "failed"}
LIVENESS_COLORS = {"alive": (110, 220, 110), "stale": (250, 200, 70), "gone": (255, 100, 100)}
COLUMNS = ("process", "state", "age [s]", "health", "rate [Hz]", "host", "pid", "last error")


def liveness(age_s: float) -> str:
    """alive, stale or gone, from the age of the last heartbeat [s]."""
    return "alive" if age_s <= STALE_S else "stale" if age_s <= GONE_S else "gone"


def _cell_tag(row: list[str], column: int) -> str:
    return f"system-{row[0]}-{row[5]}-{row[6]}-{column}"  # name, host, pid: one process


class SystemPanel(Panel):
    """One row per process heard on HEARTBEAT."""

    tag = window_tags.SYSTEM
    title = "System"
    draws_while_hidden = False

    def build_content(self) -> None:
        self._rows: list[list[str]] = []
        with dpg.table(
            tag="system-table",
            header_row=True,
            resizable=True,
            policy=dpg.mvTable_SizingStretchProp,
        ):
            for column in COLUMNS:
                dpg.add_table_column(label=column)
        dpg.add_text("no heartbeats yet", tag="system-empty")

    def draw(self) -> None:
        now_s = self.ui.monotonic()
        rows = []
        for (name, _host, _pid), (beat, heard_s) in sorted(self.ui.inbox.heartbeats.items()):
            age_s = now_s - heard_s
            rows.append(
                [
                    name,
                    liveness(age_s),
                    f"{age_s:.1f}",
                    HEALTH.get(beat.health, str(beat.health)),
                    f"{beat.rate_hz:.0f}/{beat.expected_rate_hz:.0f}",
                    beat.hostname,
                    str(beat.pid),
                    beat.last_error,
                ]
            )
        dpg.configure_item("system-empty", show=not rows)
        if [row[:2] + row[3:] for row in rows] != [row[:2] + row[3:] for row in self._rows]:
            dpg.delete_item("system-table", children_only=True, slot=1)
            for row in rows:
                with dpg.table_row(parent="system-table"):
                    for index, cell in enumerate(row):
                        color = LIVENESS_COLORS[row[1]] if index == 1 else (220, 220, 220)
                        dpg.add_text(cell, color=color, tag=_cell_tag(row, index))
        else:
            for row in rows:
                dpg.set_value(_cell_tag(row, 2), row[2])
        self._rows = rows

    def state(self) -> dict[str, Any]:
        return {"processes": [dict(zip(COLUMNS, row)) for row in self._rows]}
