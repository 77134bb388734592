"""The timeline panel on a synthetic run: open, scrub, step; it shows the timeline's tree."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from types import SimpleNamespace

import dearpygui.dearpygui as dpg
import pytest
from operator_ui.app.view_state import ViewState
from operator_ui.panels.timeline_panel import TimelinePanel, outline
from operator_ui.timeline.synthetic_run import START_US, write_synthetic_run
from operator_ui.timeline.timeline_event import EventKind

from lcmtypes import channels


@pytest.fixture(scope="module")
def run_log(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("panel") / "run.lcmlog"
    write_synthetic_run(path, 12.0, edit_every_s=2.0)
    return path


@pytest.fixture
def panel() -> Iterator[TimelinePanel]:
    dpg.create_context()  # items work without a viewport
    panel = TimelinePanel(SimpleNamespace(view=ViewState(), replay=None))  # type: ignore[arg-type]
    panel.build()
    try:
        yield panel
    finally:
        dpg.destroy_context()


def test_opening_and_scrubbing_shows_the_tree_at_that_time(
    panel: TimelinePanel, run_log: Path
) -> None:
    dpg.set_value("timeline-file", str(run_log))
    dpg.get_item_callback("timeline-open")()
    dpg.get_item_callback("timeline-time")("timeline-time", 6.5)
    panel.draw()

    shown = panel.state()
    assert shown["time_s"] == 6.5
    replica = panel.timeline.tree_at(6.5)
    assert shown["tree"] == outline(replica)
    assert shown["tree"][0] == "door/DoorTraversal.json  [DoorTraversal]"
    assert len(shown["tree"]) == len(replica.tree) + 1
    condition = "      Is robot close to panel  [ConditionNode]"
    assert any(line.startswith(condition) for line in shown["tree"])
    assert "run.lcmlog: 6.50 of" in shown["status"]
    assert shown["shows"].startswith("the twin, camera and plots show this log at 6.50 s")
    assert panel.ui.view.message.endswith("open")
    replay = panel.ui.replay  # what the app's other panels now read instead of the inbox
    assert replay.monotonic() == 6.5
    state = replay.latest(channels.ROBOT_STATE)  # tick 194, the last at or before 6.5 s
    assert state.pelvis_pose.position.x == pytest.approx(0.01 * 194 / 30)
    assert replay.latest(channels.CAMERA_COLOR).utime == START_US + 6_000_000


def test_live_and_a_closed_window_give_the_other_panels_the_live_inbox_back(
    panel: TimelinePanel, run_log: Path
) -> None:
    panel.open(run_log)
    panel.seek(3.0)
    assert panel.ui.replay is not None
    panel.hidden()  # the app calls it on each frame the window is closed
    assert panel.ui.replay is None
    panel.draw()  # shown again: the log shows again, where it was
    assert panel.ui.replay.monotonic() == 3.0

    dpg.get_item_callback("timeline-live")()
    panel.draw()
    assert panel.ui.replay is None and panel.timeline is None
    assert panel.state()["status"] == "no log open" and panel.state()["tree"] == []
    assert panel.ui.view.message.startswith("timeline: closed")


def test_step_buttons_go_to_the_next_and_previous_event(
    panel: TimelinePanel, run_log: Path
) -> None:
    panel.open(run_log)
    next_edit = dpg.get_item_callback(f"timeline-next-{EventKind.EDIT.name}")
    next_edit(0, None, (EventKind.EDIT, True))
    panel.draw()
    first_edit = panel.time_s
    assert first_edit > 0 and "edit" in panel.state()["event"]

    dpg.get_item_callback(f"timeline-previous-{EventKind.LEAF_START.name}")(
        0, None, (EventKind.LEAF_START, False)
    )
    panel.draw()
    assert panel.time_s < first_edit and "leaf start" in panel.state()["event"]


def test_a_bad_file_is_reported_and_nothing_opens(panel: TimelinePanel, tmp_path: Path) -> None:
    dpg.set_value("timeline-file", str(tmp_path / "missing.lcmlog"))
    dpg.get_item_callback("timeline-open")()
    assert panel.timeline is None
    assert panel.ui.view.message_is_error and "no log file" in panel.ui.view.message
