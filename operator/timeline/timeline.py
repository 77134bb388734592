"""The timeline engine: any time of a log -> the robot's tree as its replica held it and the
messages the app's other panels show then; stepping between events."""

from __future__ import annotations

import bisect
import importlib
from dataclasses import dataclass
from typing import Any

import lcm
from operator_ui.timeline.log_index import LogIndex, feed
from operator_ui.timeline.log_messages import LogMessages
from operator_ui.timeline.timeline_event import EventKind, TimelineEvent
from operator_ui.timeline.tree_keyframe import restore

from behaviors.fields.replica_role import ReplicaRole
from behaviors.sync import tree_message_codec as codec
from behaviors.sync.tree_replica import TreeReplica
from lcmtypes import channels


@dataclass
class TimelineView:
    """What the log shows at one time.

    Attributes:
        time_s: the time asked for, from the log's first event [s].
        replica: an operator replica holding the robot's tree as published by then (read it,
            do not edit it).
        messages: the log's messages at then, as the inbox's panels read them.
    """

    time_s: float
    replica: TreeReplica
    messages: LogMessages


class Timeline:
    """Answers questions about one indexed log.

    Args:
        index: the log's index.
    """

    def __init__(self, index: LogIndex) -> None:
        self.index = index
        self._log = lcm.EventLog(str(index.path), "r")
        self._classes: dict[str, type] = {}
        self._previous: tuple[int, TreeReplica] | None = None  # (publications fed, replica)

    def tree_at(self, time_s: float) -> TreeReplica:
        """The robot's tree after every tree publication at or before ``time_s``: the newest
        keyframe before it, then the publications since; or, scrubbing forward past no newer
        keyframe, the previous answer fed the publications since it. So the answer is valid
        until the next call (read it, do not keep it)."""
        count = self.index.publications_until(time_s)
        keyframe = self.index.keyframe_before(count - 1)
        previous = self._previous
        if (
            previous is not None
            and previous[0] <= count
            and (keyframe is None or keyframe.publication < previous[0])
        ):
            start, replica = previous
        elif keyframe is None:
            replica, start = TreeReplica(ReplicaRole.OPERATOR), 0
        else:
            replica, start = restore(keyframe.data), keyframe.publication + 1
        times, publications = self.index.publication_times_s, self.index.publications
        for number in range(start, count):
            feed(replica, codec.decode(publications[number]), times[number])
        self._previous = (count, replica)
        return replica

    def view(self, time_s: float) -> TimelineView:
        """Everything the timeline shows at ``time_s``."""
        return TimelineView(time_s, self.tree_at(time_s), self.messages_at(time_s))

    def messages_at(self, time_s: float) -> LogMessages:
        """The log's messages at ``time_s``, read as they are asked for."""
        return LogMessages(self.index.channels, self._read, time_s, lambda: self.tree_at(time_s))

    def step(
        self, time_s: float, forward: bool, kinds: frozenset[EventKind] = frozenset(EventKind)
    ) -> TimelineEvent | None:
        """The first event of one of ``kinds`` after ``time_s`` (or the last one before it)."""
        events = [event for event in self.index.events if event.kind in kinds]
        times = [event.time_s for event in events]
        if forward:
            position = bisect.bisect_right(times, time_s)
            return events[position] if position < len(events) else None
        position = bisect.bisect_left(times, time_s)
        return events[position - 1] if position else None

    def _read(self, channel: str, offset: int) -> Any:
        self._log.seek(offset)
        event = self._log.read_next_event()
        cls = self._classes.get(channel)
        if cls is None:
            type_name = channels.CHANNEL_TYPES[channel]
            cls = getattr(importlib.import_module(f"lcmtypes.{type_name}"), type_name)
            self._classes[channel] = cls
        return cls.decode(event.data)  # type: ignore[union-attr]
