"""What the camera, twin and plots panels read of the inbox, answered from a log at one time."""

from __future__ import annotations

import bisect
from collections.abc import Callable
from typing import Any

from operator_ui.app.message_inbox import HISTORY_CHANNELS, HISTORY_S
from operator_ui.timeline.log_index import ChannelIndex
from operator_ui.timeline.log_scene import MOST_MESSAGES_BACK, is_robot_scene, scene_at

from behaviors.fields.replica_role import ReplicaRole
from behaviors.scene.scene_object import SceneObject
from behaviors.sync.tree_replica import TreeReplica
from lcmtypes import channels

HISTORY_POINTS = 300
"""Most messages of a history channel read for the plots' window (evenly thinned)."""
SAMPLE_PERIOD_S = 0.2
"""Spacing of the sampled rows (the plots panel's live sampling period) [s]."""
BEHAVIOR = "behavior"
CONTROLLERS = ("controller", "kinematic-robot")
NAN = float("nan")


class LogMessages:
    """The read side of ``MessageInbox`` over a log at time ``time_s``: the newest message of a
    channel at or before then, the histories and heartbeats of the window before it, and the
    plots panel's sampled rows; times are the log's [s from its first event].

    It also answers what the twin draws from the replicas while a log is shown: the robot's
    tree (``replica``) and scene (``scene_objects``) at the time shown.

    Each answer reads only the messages it needs, through the log index's file offsets, the
    first time it is asked for (a panel that is closed costs nothing), and is kept.

    Args:
        index: where each channel's messages are (``LogIndex.channels``).
        read: decodes the message of a channel at a file offset.
        time_s: the time shown [s].
        tree_at: the robot's tree replica at the time shown (``Timeline.tree_at``); None: an
            operator replica with no tree.
    """

    def __init__(
        self,
        index: dict[str, ChannelIndex],
        read: Callable[[str, int], Any],
        time_s: float,
        tree_at: Callable[[], TreeReplica] | None = None,
    ) -> None:
        self.time_s = time_s
        self._index = index
        self._read = read
        self._tree_at = tree_at or (lambda: TreeReplica(ReplicaRole.OPERATOR))
        self._scene: dict[str, SceneObject] | None = None
        self._latest: dict[str, tuple[Any, float] | None] = {}
        self._history: dict[str, list[tuple[float, Any]]] | None = None
        self._heartbeats: dict[str, tuple[Any, float]] | None = None
        self._beat_series: list[tuple[float, Any]] | None = None
        self._samples: list[tuple[float, ...]] | None = None

    def monotonic(self) -> float:
        """The clock the panels draw against: the time shown [s]."""
        return self.time_s

    def latest(self, channel: str) -> Any:
        """The newest message of ``channel`` at or before the time shown, or None."""
        found = self._newest(channel)
        return None if found is None else found[0]

    @property
    def replica(self) -> TreeReplica:
        """The robot's tree as the log had it at the time shown (read it, do not keep it)."""
        return self._tree_at()

    @property
    def scene_objects(self) -> dict[str, SceneObject]:
        """The robot's behavior scene as the log had it at the time shown."""
        if self._scene is None:
            run = self._newest_back_to(channels.BEHAVIOR_SCENE, is_robot_scene, MOST_MESSAGES_BACK)
            self._scene = scene_at(run, self.replica)
        return self._scene

    def age_s(self, channel: str) -> float | None:
        """How long before the time shown the newest message of ``channel`` was logged."""
        found = self._newest(channel)
        return None if found is None else self.time_s - found[1]

    @property
    def history(self) -> dict[str, list[tuple[float, Any]]]:
        """(time [s], message) of each history channel over the window before the time shown,
        at most ``HISTORY_POINTS`` each."""
        if self._history is None:
            self._history = {
                channel: self._window(channel, HISTORY_POINTS) for channel in HISTORY_CHANNELS
            }
        return self._history

    @property
    def heartbeats(self) -> dict[str, tuple[Any, float]]:
        """process name -> (newest heartbeat in the window, its time [s])."""
        if self._heartbeats is None:
            self._heartbeats = {beat.process_name: (beat, time_s) for time_s, beat in self._beats()}
        return self._heartbeats

    def samples(self) -> list[tuple[float, ...]]:
        """The plots panel's sampled rows over the window, every ``SAMPLE_PERIOD_S``:
        (time, tree messages per s, lost, clock offset, bound, behavior rate, controller rate).

        The log holds what was sent, not what an operator lost, nor a clock estimate: those
        columns are NaN; the rates are the processes' own heartbeats."""
        if self._samples is None:
            self._samples = self._sampled_rows()
        return self._samples

    def _sampled_rows(self) -> list[tuple[float, ...]]:
        tree = self._index.get(channels.BEHAVIOR_TREE, ChannelIndex()).times_s
        beats = self._beats()
        beat_times = [time_s for time_s, _ in beats]
        rows: list[tuple[float, ...]] = []
        start_s = max(0.0, self.time_s - HISTORY_S)
        steps = int((self.time_s - start_s) / SAMPLE_PERIOD_S)
        for step in range(steps + 1):
            at_s = self.time_s - (steps - step) * SAMPLE_PERIOD_S
            count = bisect.bisect_right(tree, at_s) - bisect.bisect_right(
                tree, at_s - SAMPLE_PERIOD_S
            )
            newest = bisect.bisect_right(beat_times, at_s)
            rows.append(
                (
                    at_s,
                    count / SAMPLE_PERIOD_S,
                    NAN,
                    NAN,
                    NAN,
                    _rate(beats, newest, (BEHAVIOR,)),
                    _rate(beats, newest, CONTROLLERS),
                )
            )
        return rows

    def _newest(self, channel: str) -> tuple[Any, float] | None:
        if channel not in self._latest:
            index = self._index.get(channel)
            position = 0 if index is None else bisect.bisect_right(index.times_s, self.time_s)
            self._latest[channel] = (
                None
                if index is None or position == 0
                else (self._read(channel, index.offsets[position - 1]), index.times_s[position - 1])
            )
        return self._latest[channel]

    def _beats(self) -> list[tuple[float, Any]]:
        if self._beat_series is None:
            self._beat_series = self._window(channels.HEARTBEAT, None)
        return self._beat_series

    def _newest_back_to(self, channel: str, stop: Callable[[Any], bool], most: int) -> list[Any]:
        """The messages of ``channel`` at or before the time shown, oldest first, from the
        newest one for which ``stop`` holds (or from ``most`` back) on."""
        index = self._index.get(channel)
        if index is None:
            return []
        last = bisect.bisect_right(index.times_s, self.time_s)
        run = []
        for position in range(last - 1, max(-1, last - 1 - most), -1):
            message = self._read(channel, index.offsets[position])
            run.append(message)
            if stop(message):
                break
        return run[::-1]

    def _window(self, channel: str, most: int | None) -> list[tuple[float, Any]]:
        """(time, message) of ``channel`` over the window, thinned evenly to ``most``."""
        index = self._index.get(channel)
        if index is None:
            return []
        first = bisect.bisect_left(index.times_s, self.time_s - HISTORY_S)
        last = bisect.bisect_right(index.times_s, self.time_s)
        stride = 1 if most is None else max(1, -(-(last - first) // most))
        picked = range(last - 1, first - 1, -stride)[::-1]  # the newest is always shown
        return [(index.times_s[i], self._read(channel, index.offsets[i])) for i in picked]


def _rate(beats: list[tuple[float, Any]], newest: int, names: tuple[str, ...]) -> float:
    """The rate of the newest heartbeat of one of ``names`` among ``beats[:newest]`` [Hz]."""
    for position in range(newest - 1, max(-1, newest - 50), -1):
        beat = beats[position][1]
        if beat.process_name in names:
            return float(beat.rate_hz)
    return NAN
