"""One pass over an LCM log: where each channel's messages are, the robot's tree publications,
tree keyframes, and the moments worth stepping to."""

from __future__ import annotations

import bisect
from dataclasses import dataclass, field
from pathlib import Path

import lcm
from operator_ui.timeline.timeline_event import EventKind, TimelineEvent
from operator_ui.timeline.tree_keyframe import keyframe_bytes

from behaviors.errors import StackError
from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.sync import tree_message_codec as codec
from behaviors.sync.sync_message_error import SyncMessageError
from behaviors.sync.tree_replica import TreeReplica
from behaviors.sync.tree_snapshot import TreeSnapshot
from lcmtypes import channels

KEYFRAME_EVERY_S = 1.0
"""Log time between two tree keyframes: a seek replays at most this much of the tree [s]
(replaying a publication of a 155-node tree costs about 0.5-1 ms, restoring a keyframe 6)."""
US = 1e6


class LogIndexError(StackError):
    """A log cannot be indexed."""


@dataclass
class ChannelIndex:
    """Where one channel's events are: log times [s from the first event] and file offsets."""

    times_s: list[float] = field(default_factory=list)
    offsets: list[int] = field(default_factory=list)


@dataclass(frozen=True)
class TreeKeyframe:
    """The robot's tree as the log had built it after robot publication ``publication``."""

    time_s: float
    publication: int
    data: bytes


def feed(replica: TreeReplica, snapshot: TreeSnapshot, time_s: float) -> None:
    """How the timeline (and its test's reference) apply one robot publication: one tick."""
    replica.receive(snapshot)
    replica.apply_received(time_s)


class LogIndex:
    """Reads a log once and keeps what the timeline needs to answer any time quickly.

    Kept: per channel the time and file offset of every event (messages are read again on
    demand); the BEHAVIOR_TREE publications (their bytes); a keyframe of the tree every
    ``keyframe_every_s``; and the edits, leaf starts and failures, found by feeding the
    publications to an operator replica in order, exactly as a listener would have.

    Every replica's publications are fed, not only the robot's: the robot does not resend an
    operator's edit that the operator already published, so the operator's publication is
    where the log has it first, and merging it by the same rules the robot used gives the
    robot's tree at that moment; status comes only from the robot.

    Args:
        path: the LCM event log.
        keyframe_every_s: log time between tree keyframes [s].
    """

    def __init__(self, path: Path, keyframe_every_s: float = KEYFRAME_EVERY_S) -> None:
        if not path.is_file():
            raise LogIndexError(f"no log file {path}")
        self.path = path
        self.channels: dict[str, ChannelIndex] = {}
        self.publication_times_s: list[float] = []
        self.publications: list[bytes] = []
        self.keyframes: list[TreeKeyframe] = []
        self.events: list[TimelineEvent] = []
        self.rejected = 0
        self.first_utime = 0
        self.duration_s = 0.0
        self._build(keyframe_every_s)

    def _build(self, keyframe_every_s: float) -> None:
        try:
            log = lcm.EventLog(str(self.path), "r")
        except (OSError, ValueError) as error:
            raise LogIndexError(f"{self.path}: not an LCM event log ({error})") from None
        replica = TreeReplica(ReplicaRole.OPERATOR)
        watcher = _EventFinder()
        next_keyframe_s = keyframe_every_s
        first: int | None = None
        while True:
            offset = log.tell()
            event = log.read_next_event()
            if event is None:
                break
            if first is None:
                first = self.first_utime = event.timestamp
            time_s = (event.timestamp - first) / US
            index = self.channels.setdefault(event.channel, ChannelIndex())
            index.times_s.append(time_s)
            index.offsets.append(offset)
            self.duration_s = time_s
            if event.channel != channels.BEHAVIOR_TREE:
                continue
            try:
                snapshot = codec.decode(event.data)
            except SyncMessageError:
                self.rejected += 1
                continue
            feed(replica, snapshot, time_s)
            self.publication_times_s.append(time_s)
            self.publications.append(event.data)  # bytes: a decoded one is ten times larger
            self.events += watcher.after(replica, snapshot, time_s)
            if time_s >= next_keyframe_s and replica.tree is not None:
                self.keyframes.append(
                    TreeKeyframe(time_s, len(self.publications) - 1, keyframe_bytes(replica))
                )
                next_keyframe_s = time_s + keyframe_every_s
        log.close()
        if first is None:
            raise LogIndexError(f"{self.path}: the log has no events")

    def publications_until(self, time_s: float) -> int:
        """How many tree publications the log holds at or before ``time_s``."""
        return bisect.bisect_right(self.publication_times_s, time_s)

    def keyframe_before(self, publication: int) -> TreeKeyframe | None:
        """The newest keyframe taken at or before publication index ``publication``."""
        position = bisect.bisect_right(self.keyframes, publication, key=lambda k: k.publication)
        return self.keyframes[position - 1] if position else None


class _EventFinder:
    """Compares each publication with what came before to find edits, starts and failures."""

    def __init__(self) -> None:
        self.hashes: dict[int, int] = {}
        self.locations: dict[int, object] = {}
        self.records: dict[int, dict[str, object]] = {}
        self.executing: dict[int, bool] = {}
        self.failed: dict[int, bool] = {}
        self.execution: dict[str, object] = {}
        self.root_record: object = None
        self.synced = False

    def after(
        self, replica: TreeReplica, snapshot: TreeSnapshot, time_s: float
    ) -> list[TimelineEvent]:
        tree = replica.tree
        if tree is None:
            return []
        found: list[TimelineEvent] = []
        if self.synced and replica.root_modified != self.root_record:
            found.append(TimelineEvent(time_s, EventKind.EDIT, 0, f"new tree {tree.root.name}"))
        self.root_record = replica.root_modified
        for name in replica.control.values():
            record = replica.control.modified(name)
            if self.synced and self.execution.get(name) != record:
                value = replica.control.values()[name]
                found.append(TimelineEvent(
                    time_s, EventKind.EDIT, 0,
                    f"execution {name} {value} by {record.writer_id:x}",
                ))
            self.execution[name] = record
        from_robot = snapshot.sender_role is ReplicaRole.ROBOT
        for header in snapshot.headers:
            node_id = header.node_id
            if node_id not in tree:
                continue
            state = replica.node(node_id)
            path = tree.path_of(state)
            digest, location = replica.hash_of(node_id), replica.location_of(node_id).modified
            known = node_id in self.hashes
            if self.synced and not known:
                found.append(TimelineEvent(time_s, EventKind.EDIT, node_id, f"added {path}"))
            elif known and self.locations[node_id] != location:
                found.append(TimelineEvent(time_s, EventKind.EDIT, node_id, f"moved {path}"))
            if known and self.hashes[node_id] != digest:
                old = self.records[node_id]
                changed = [
                    f"{name} by {state.definition.modified(name).writer_id:x}"
                    for name in state.definition.values()
                    if state.definition.modified(name) != old.get(name)
                ]
                if changed:
                    found.append(TimelineEvent(
                        time_s, EventKind.EDIT, node_id, f"{path}: {', '.join(changed)}"
                    ))
            self.hashes[node_id], self.locations[node_id] = digest, location
            self.records[node_id] = {
                name: state.definition.modified(name) for name in state.definition.values()
            }
            if from_robot and node_id in snapshot.payloads and isinstance(state, ActionNodeState):
                if state.is_executing and not self.executing.get(node_id, False):
                    found.append(TimelineEvent(time_s, EventKind.LEAF_START, node_id, path))
                if state.has_failed and not self.failed.get(node_id, False):
                    found.append(TimelineEvent(time_s, EventKind.FAILURE, node_id, path))
                self.executing[node_id] = bool(state.is_executing)
                self.failed[node_id] = bool(state.has_failed)
        in_tree = {state.id for state in tree} if snapshot.all_headers else set(self.hashes)
        gone_ids = set(self.hashes) - in_tree
        for gone in gone_ids:
            found.append(TimelineEvent(time_s, EventKind.EDIT, gone, f"deleted node {gone}"))
            for table in (self.hashes, self.locations, self.records):
                table.pop(gone, None)  # type: ignore[attr-defined]
        if not replica.waiting_for_data:
            self.synced = True
        return found
