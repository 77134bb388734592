"""Tests of the timeline engine on a synthetic run with operator edits: the tree at any time is
the one a replica fed the log up to then builds; stepping; latest messages; plots."""

from __future__ import annotations

import random
from pathlib import Path
from typing import Any

import lcm
import pytest
from operator_ui.app.message_inbox import HISTORY_S
from operator_ui.timeline.log_index import LogIndex, LogIndexError, feed
from operator_ui.timeline.log_messages import HISTORY_POINTS, SAMPLE_PERIOD_S
from operator_ui.timeline.synthetic_run import START_US, write_synthetic_run
from operator_ui.timeline.timeline import Timeline
from operator_ui.timeline.timeline_event import EventKind

from behaviors.fields.bidirectional_field import BidirectionalField
from behaviors.fields.replica_role import ReplicaRole
from behaviors.sync import tree_message_codec as codec
from behaviors.sync.tree_replica import TreeReplica
from lcmtypes import channels

DURATION_S = 40.0


def picture(replica: TreeReplica) -> dict[str, Any]:
    """Everything a person sees of a replica: shape, every field with its record, status,
    execution fields with records."""
    tree = replica.tree
    if tree is None:
        return {}
    return {
        "root": replica.root_id,
        "shape": [
            (s.id, s.definition.json_type, s.parent.id if s.parent else 0,
             [c.id for c in s.children])
            for s in tree
        ],
        "content": {
            s.id: {
                name: (field.value, field.modified)
                for name, field in s.definition.fields.items()
                if isinstance(field, BidirectionalField)
            }
            for s in tree
        },
        "status": {s.id: s.values() for s in tree},
        "execution": {
            name: (value, replica.control.modified(name))
            for name, value in replica.control.values().items()
        },
    }


def reference_pictures(path: Path, times_s: list[float]) -> dict[float, dict[str, Any]]:
    """A plain replica fed every tree publication of the log in order, looked at each time."""
    replica = TreeReplica(ReplicaRole.OPERATOR)
    pending = sorted(times_s)
    pictures: dict[float, dict[str, Any]] = {}
    first = None
    for event in lcm.EventLog(str(path), "r"):
        first = event.timestamp if first is None else first
        time_s = (event.timestamp - first) / 1e6
        while pending and pending[0] < time_s:
            pictures[pending.pop(0)] = picture(replica)
        if event.channel == channels.BEHAVIOR_TREE:
            feed(replica, codec.decode(event.data), time_s)
    for time_s in pending:
        pictures[time_s] = picture(replica)
    return pictures


@pytest.fixture(scope="module")
def run_log(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("timeline") / "run.lcmlog"
    write_synthetic_run(path, DURATION_S, edit_every_s=2.0)
    return path


@pytest.fixture(scope="module")
def timeline(run_log: Path) -> Timeline:
    return Timeline(LogIndex(run_log, keyframe_every_s=3.0))


@pytest.mark.slow
def test_the_tree_at_sampled_times_is_what_a_replica_fed_the_log_builds(
    run_log: Path, timeline: Timeline
) -> None:
    rng = random.Random(4)
    times = [0.0, 0.5, 3.0, 3.01, DURATION_S] + [rng.uniform(0, DURATION_S) for _ in range(12)]
    times += [keyframe.time_s for keyframe in timeline.index.keyframes[:3]]
    sweep = [10.0 + 0.13 * step for step in range(30)]  # scrubbing forward: no restore
    expected = reference_pictures(run_log, times + sweep)

    for time_s in times + sweep:
        assert picture(timeline.tree_at(time_s)) == expected[time_s], f"at {time_s} s"
    assert len(timeline.index.keyframes) >= 10  # the seeks above started from keyframes


def test_the_run_s_edits_starts_and_failures_are_events_in_time_order(timeline: Timeline) -> None:
    events = timeline.index.events
    kinds = {event.kind for event in events}
    assert kinds == {EventKind.EDIT, EventKind.LEAF_START, EventKind.FAILURE}
    assert [event.time_s for event in events] == sorted(event.time_s for event in events)
    descriptions = " | ".join(event.description for event in events if event.kind is EventKind.EDIT)
    assert "notes by be" in descriptions  # the operator's replica id (0xBE) wrote it
    assert "moved " in descriptions and "added " in descriptions and "deleted node" in descriptions
    starts = [event for event in events if event.kind is EventKind.LEAF_START]
    assert starts[0].time_s == 0.0 and starts[1].time_s == pytest.approx(1.5, abs=0.05)


def test_step_goes_to_the_next_and_previous_event_of_a_kind(timeline: Timeline) -> None:
    edits = [event for event in timeline.index.events if event.kind is EventKind.EDIT]
    middle = edits[3]

    after = timeline.step(middle.time_s, forward=True, kinds=frozenset({EventKind.EDIT}))
    before = timeline.step(middle.time_s, forward=False, kinds=frozenset({EventKind.EDIT}))

    assert after is not None and after.time_s > middle.time_s
    assert before is not None and before.time_s < middle.time_s
    assert timeline.step(DURATION_S + 1, forward=True) is None
    failure = timeline.step(0.0, True, frozenset({EventKind.FAILURE}))
    assert failure is not None
    assert timeline.tree_at(failure.time_s).node(failure.node_id).has_failed is True
    assert timeline.tree_at(failure.time_s - 0.01).node(failure.node_id).has_failed is False


def test_the_view_has_the_panels_messages_at_that_time(timeline: Timeline) -> None:
    messages = timeline.view(10.02).messages
    assert messages.monotonic() == 10.02
    assert messages.latest(channels.ROBOT_STATE).utime == START_US + round(10.0 * 1e6)
    assert messages.latest(channels.CAMERA_COLOR).utime == START_US + 10_000_000
    assert messages.age_s(channels.CAMERA_COLOR) == pytest.approx(0.02, abs=1e-3)
    assert messages.latest(channels.DETECTIONS).detections[0].x_min == 10.0
    assert timeline.messages_at(-1.0).latest(channels.CAMERA_COLOR) is None
    assert timeline.messages_at(-1.0).age_s(channels.CAMERA_COLOR) is None
    assert messages.latest("NO_SUCH_CHANNEL") is None


def test_the_view_has_the_robots_scene_and_tree_at_that_time(timeline: Timeline) -> None:
    messages = timeline.messages_at(10.02)
    panel = messages.scene_objects["DoorPanel"]  # the robot's newest scene: tick 300
    assert panel.pose["x"] == pytest.approx(1.0 + 0.1 * 10.0)
    assert panel.is_established is True
    assert messages.replica.tree is not None
    assert messages.replica.tree.root.name == "door/DoorTraversal.json"
    assert timeline.messages_at(1.9).scene_objects == {}  # before the robot perceived it
    assert timeline.messages_at(-1.0).scene_objects == {}


def test_the_plots_read_the_window_before_that_time_thinned(timeline: Timeline) -> None:
    messages = timeline.messages_at(35.0)
    history = messages.history[channels.CONTROLLER_STATUS]
    times = [time_s for time_s, _ in history]
    assert times == sorted(times) and times[-1] == pytest.approx(35.0, abs=0.04)
    assert times[0] >= 35.0 - HISTORY_S
    assert len(history) == HISTORY_POINTS  # 900 in the window, every third read
    for time_s, status in history:
        assert status.qp_solve_time_s == pytest.approx(1e-4 * (1 + round(time_s * 30) % 10))
    assert {name: beat.rate_hz for name, (beat, _) in messages.heartbeats.items()} == {
        "behavior": 30.0, "controller": 500.0
    }
    rows = messages.samples()
    assert rows[-1][0] == 35.0 and rows[0][0] == pytest.approx(5.0)
    assert len(rows) == round(HISTORY_S / SAMPLE_PERIOD_S) + 1
    tree_rates = sorted(row[1] for row in rows)
    assert tree_rates[len(rows) // 2] == pytest.approx(30.0, abs=5.0)  # the robot at 30 Hz
    assert all(row[5] == 30.0 and row[6] == 500.0 for row in rows[2:])
    early = timeline.messages_at(0.1)
    assert len(early.history[channels.CONTROLLER_STATUS]) == 3  # ticks 0-2
    assert early.samples()[0][0] == pytest.approx(0.1)


def test_a_missing_or_foreign_file_is_refused_with_its_name(tmp_path: Path) -> None:
    with pytest.raises(LogIndexError, match="no log file"):
        LogIndex(tmp_path / "missing.lcmlog")
    junk = tmp_path / "junk.lcmlog"
    junk.write_bytes(b"junk" * 100)
    with pytest.raises(LogIndexError, match="junk.lcmlog"):
        LogIndex(junk)
