"""The timeline: open a recorded log and scrub it; the robot's tree at t, and the twin, camera
and plots panels showing the log's messages at t until it is closed."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import dearpygui.dearpygui as dpg
from operator_ui.app import window_tags
from operator_ui.client.tree_printer import status_flags
from operator_ui.panels.panel import Panel
from operator_ui.timeline.log_index import LogIndex
from operator_ui.timeline.timeline import Timeline, TimelineView
from operator_ui.timeline.timeline_event import EventKind

from behaviors.cli.outline import short_type
from behaviors.errors import StackError
from behaviors.sync.tree_replica import TreeReplica

STEPS = (
    ("edit", EventKind.EDIT),
    ("leaf start", EventKind.LEAF_START),
    ("failure", EventKind.FAILURE),
)


def outline(replica: TreeReplica) -> list[str]:
    """The tree indented by depth with each node's status, then the execution fields (plain
    ASCII: the UI font has no box-drawing characters)."""
    tree = replica.tree
    if tree is None:
        return ["(no tree at this time)"]
    lines = []
    for state in tree:
        depth = len(tree.path_of(state).strip("/").split("/")) if state is not tree.root else 0
        lines.append(
            f"{'  ' * depth}{state.name}  [{short_type(state.definition)}]{status_flags(state)}"
        )
    control = ", ".join(f"{name} {value}" for name, value in replica.control.values().items())
    lines.append(f"execution: {control}")
    return lines


class TimelinePanel(Panel):
    """A read-only view of a log beside the live tree: it draws the timeline's replica at the
    chosen time (never the live one), so scrubbing changes nothing on the robot.

    While a log is open and this window is shown, the app's twin, camera and plots panels draw
    the log's messages at the chosen time (``AppContext.replay``) instead of the live inbox's;
    *Live* (closing the log) or closing the window gives them back the live ones."""

    tag = window_tags.TIMELINE
    title = "Timeline"

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.timeline: Timeline | None = None
        self.time_s = 0.0
        self.view: TimelineView | None = None
        self._shown_time_s: float | None = None

    def build_content(self) -> None:
        with dpg.group(horizontal=True):
            dpg.add_input_text(tag="timeline-file", hint="an LCM log (bin/record)", width=360)
            dpg.add_button(label="Open", tag="timeline-open", callback=self._open)
            dpg.add_button(label="Live", tag="timeline-live", callback=self.close)
        dpg.add_slider_float(
            tag="timeline-time", min_value=0.0, max_value=1.0, width=-1, format="%.2f s",
            callback=lambda _sender, value: self.seek(float(value)),
        )
        with dpg.group(horizontal=True):
            for label, kind in STEPS:
                dpg.add_button(label=f"< {label}", tag=f"timeline-previous-{kind.name}",
                               user_data=(kind, False), callback=self._step)
                dpg.add_button(label=f"{label} >", tag=f"timeline-next-{kind.name}",
                               user_data=(kind, True), callback=self._step)
        dpg.add_text("no log open", tag="timeline-status")
        dpg.add_text("", tag="timeline-event", color=(250, 200, 70))
        dpg.add_text("", tag="timeline-shows")
        dpg.add_text("", tag="timeline-tree")

    def open(self, path: Path) -> None:
        """Index a log (once) and show its beginning."""
        self.timeline = Timeline(LogIndex(path))
        dpg.set_value("timeline-file", str(path))
        dpg.configure_item("timeline-time", max_value=max(self.timeline.index.duration_s, 1e-3))
        self.seek(0.0)

    def seek(self, time_s: float) -> None:
        """Show the log at ``time_s`` (from its first event) [s]; the other panels too."""
        if self.timeline is not None:
            self.time_s = min(max(0.0, time_s), self.timeline.index.duration_s)
            self.ui.replay = self.timeline.messages_at(self.time_s)

    def close(self) -> None:
        """Close the log: every panel shows live messages again."""
        self.timeline, self.view, self._shown_time_s = None, None, None
        self.ui.replay = None
        dpg.set_value("timeline-status", "no log open")
        for tag in ("timeline-event", "timeline-shows", "timeline-tree"):
            dpg.set_value(tag, "")
        self.ui.view.say("timeline: closed; the twin, camera and plots show live messages")

    def hidden(self) -> None:
        """A closed window shows nothing: the other panels go back to live (the log stays
        open, and shows again with the window)."""
        self.ui.replay = None

    def draw(self) -> None:
        timeline = self.timeline
        if timeline is not None and self.ui.replay is None:  # shown again after being closed
            self.ui.replay = timeline.messages_at(self.time_s)
        if timeline is None or self._shown_time_s == self.time_s:
            return
        self.view = view = TimelineView(self.time_s, timeline.tree_at(self.time_s), self.ui.replay)
        self._shown_time_s = self.time_s
        index = timeline.index
        dpg.set_value("timeline-time", self.time_s)
        dpg.set_value(
            "timeline-status",
            f"{index.path.name}: {self.time_s:.2f} of {index.duration_s:.2f} s, "
            f"{len(index.events)} events",
        )
        last = timeline.step(self.time_s + 1e-9, forward=False)
        dpg.set_value("timeline-event", f"last event: {last.time_s:.2f} s {last.kind.value}: "
                      f"{last.description}" if last else "")
        dpg.set_value(
            "timeline-shows",
            f"the twin, camera and plots show this log at {self.time_s:.2f} s (Live: back to live)",
        )
        dpg.set_value("timeline-tree", "\n".join(outline(view.replica)))

    def state(self) -> dict[str, Any]:
        return {
            "file": str(self.timeline.index.path) if self.timeline else None,
            "time_s": self.time_s,
            "status": dpg.get_value("timeline-status"),
            "event": dpg.get_value("timeline-event"),
            "shows": dpg.get_value("timeline-shows"),
            "tree": dpg.get_value("timeline-tree").splitlines(),
        }

    def _open(self) -> None:
        path = Path(dpg.get_value("timeline-file").strip()).expanduser()
        try:
            self.open(path)
        except (StackError, OSError) as error:
            self.ui.view.say(f"timeline: {error}", is_error=True)
            return
        self.ui.view.say(f"timeline: {path} open")

    def _step(self, sender: int | str, value: Any, user_data: tuple[EventKind, bool]) -> None:
        kind, forward = user_data
        if self.timeline is None:
            self.ui.view.say("timeline: open a log first", is_error=True)
            return
        event = self.timeline.step(self.time_s, forward, frozenset({kind}))
        if event is None:
            self.ui.view.say(f"timeline: no {kind.value} {'after' if forward else 'before'} "
                             f"{self.time_s:.2f} s", is_error=True)
            return
        self.seek(event.time_s)
