"""One replica of the behavior tree: local edits, merging peers' snapshots, and publishing."""

from __future__ import annotations

import difflib
import math
from typing import Any

from behaviors.errors import BehaviorTreeError
from behaviors.fields.last_modified import LastModified
from behaviors.fields.modification_stamper import ModificationStamper
from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.nodes.base.node_state import NodeState
from behaviors.registry.node_registry import by_json_type, by_type_byte
from behaviors.sync.content_hash import content_hash
from behaviors.sync.node_id_allocator import NodeIdAllocator, new_replica_id
from behaviors.sync.node_location import NO_PARENT, NodeLocation
from behaviors.sync.sync_message_error import SyncMessageError
from behaviors.sync.sync_statistics import SyncStatistics
from behaviors.sync.topology_resolver import resolve_topology
from behaviors.sync.tree_snapshot import NodeHeader, NodePayload, TreeSnapshot
from behaviors.tree.behavior_tree import BehaviorTree
from behaviors.tree.execution_control import ExecutionControl

PEER_TIMEOUT_S = 1.0
ALL_HEADERS_EVERY = 30
"""Publications between two that carry every node's header (1 s at 30 Hz)."""
KEYFRAME_TICKS = 90
"""Robot publications over which every node goes once in full (3 s at 30 Hz): a rolling
keyframe, so a late joiner, a replayed log or a lost request converges from the stream alone."""
TOMBSTONE_BROADCAST_S = 3.0
"""How long a deletion goes out with every publication (later: when a peer shows the node)."""
TOMBSTONE_HORIZON_S = 60.0
"""How long a deletion is remembered at all. Every replica in touch has it within
TOMBSTONE_BROADCAST_S; a replica away for longer may come back with a copy of the deleted node,
which is then recognised by its placement's time stamp: no later than the newest forgotten
deletion. Such a copy is deleted again (a fresh tombstone with its own record) rather
than re-created, so the returning replica drops it too. (A node inserted by that replica before
it has heard the others again is numbered as old and is deleted the same way: the bounded
horizon's price.)"""


class TreeReplica:
    """The robot's or an operator's copy of the tree, kept equal to the others by merging.

    Use it through a per-tick wrapper: ``receive`` snapshots as they arrive, then each tick
    ``apply_received`` (merge, then one topology update between ticks), local work (edits, or
    the executor), ``publish``. Every edit is local and immediate; peers learn of it from the
    next publication. Merge rules:

    - Definition and execution fields: per field, the newer last-modified record wins.
    - Node locations (parent and position) and the root reference: the same, then
      ``resolve_topology`` makes one tree; deletions leave tombstones so stale copies stay
      deleted.
    - Robot-owned status: operators take the robot's values; the robot ignores anyone else's.
    - Manual-step and failure-reset requests: counted per sender, applied once on the robot.

    An operator follows one robot; when a different robot appears after its robot has been
    silent for a second (a restart, or another robot), the operator drops its copy of the tree
    and of the execution fields, with their last-modified records, and joins the new one: the
    old robot's records would otherwise outrank the new robot's values and be sent to it. Each
    publication names the robot its sender follows, and a replica ignores an operator that
    follows another robot than its own (``other-robot``): an operator that has not noticed yet
    that its robot went away cannot push the old robot's tree and records into the new one.

    Tombstones are forgotten ``tombstone_horizon_s`` after the deletion (see
    ``TOMBSTONE_HORIZON_S``), so they stay bounded however long the tree is edited.

    Args:
        role: robot or operator.
        replica_id: this replica's id (random by default).
        now_s: the current time in the agreed frame (robot time) [s].
        tombstone_horizon_s: how long a deletion is remembered [s].
    """

    def __init__(
        self,
        role: ReplicaRole,
        replica_id: int | None = None,
        now_s: float = 0.0,
        tombstone_horizon_s: float = TOMBSTONE_HORIZON_S,
    ) -> None:
        if not tombstone_horizon_s > TOMBSTONE_BROADCAST_S:
            raise ValueError(
                f"tombstone horizon {tombstone_horizon_s} s must exceed the "
                f"{TOMBSTONE_BROADCAST_S} s a deletion is broadcast"
            )
        self.tombstone_horizon_s = tombstone_horizon_s
        self.role = role
        self.id = replica_id if replica_id is not None else new_replica_id()
        self.stamper = ModificationStamper(self.id, now_s)
        self.control = ExecutionControl(self.stamper, role)
        self._new_id = NodeIdAllocator(self.id)
        self.statistics = SyncStatistics()
        self.update_number = 0
        self.robot_id: int | None = self.id if role is ReplicaRole.ROBOT else None
        self._received: list[TreeSnapshot] = []
        self._reset_tree()

    def _reset_tree(self) -> None:
        self.tree: BehaviorTree | None = None
        self.root_id = 0
        self.root_modified = LastModified()
        self._states: dict[int, NodeState] = {}
        self._locations: dict[int, NodeLocation] = {}
        self._tombstones: dict[int, LastModified] = {}
        self._tombstone_since: dict[int, float] = {}
        self._tombstones_to_send: set[int] = set()
        # when the newest forgotten deletion was made (TOMBSTONE_HORIZON_S) [s, agreed time]
        self._forgotten_until_s = -math.inf
        self._peer_types: dict[int, int] = {}
        self._needs_full: set[int] = set()
        self._send_full: set[int] = set()
        self._sent_hash: dict[int, int] = {}
        self._hash_cache: dict[int, tuple[int, int]] = {}
        self._status_version: dict[int, int] = {}
        self._status_count = 0
        self._sent_status_version: dict[int, int] = {}
        self._last_header: dict[int, NodeHeader] = {}
        self._peer_joined = True
        self._topology_dirty = False
        # what publish visits when the whole tree need not be: the nodes whose fields changed
        # (reported by the tree) and those a merge touched, in the order of the last full walk
        self._walked: BehaviorTree | None = None
        self._walked_topology = -1
        self._walk: list[NodeState] = []
        self._order: dict[int, int] = {}
        self._keyframe_ids: dict[int, list[int]] = {}
        self._changed: set[int] = set()
        self._merged: set[int] = set()

    # ----------------------------------------------------------------------------- queries

    @property
    def now_s(self) -> float:
        """The time that stamps local writes (agreed frame) [s]."""
        return self.stamper.now_s

    @now_s.setter
    def now_s(self, value: float) -> None:
        self.stamper.now_s = value

    def node(self, node_id: int) -> NodeState:
        """A node of the tree by id."""
        state = self._states.get(node_id)
        if state is None:
            raise BehaviorTreeError(f"no node with id {node_id} in this replica")
        return state

    def status_version(self, node_id: int) -> int:
        """How many times the robot has changed this node's status (as this replica knows)."""
        return self._status_version.get(node_id, 0)

    def location_of(self, node_id: int) -> NodeLocation:
        """A node's location register."""
        return self._locations.get(node_id, NodeLocation())

    def hash_of(self, node_id: int) -> int:
        """The content hash of a node's definition."""
        definition = self._states[node_id].definition
        cached = self._hash_cache.get(node_id)
        if cached is None or cached[0] != definition.revision:
            cached = (definition.revision, content_hash(definition))
            self._hash_cache[node_id] = cached
        return cached[1]

    @property
    def waiting_for_data(self) -> set[int]:
        """Nodes this replica has asked its peers for, not yet received in full."""
        return set(self._needs_full)

    # ----------------------------------------------------------------------------- edits

    def set_field(self, node_id: int, json_name: str, value: Any) -> None:
        """Edit one definition field of a node (the root's execution fields: ``set_execution``)."""
        definition = self.node(node_id).definition
        spec = self._spec(type(definition), json_name)
        setattr(definition, spec.lcm_name, value)

    def set_execution(self, json_name: str, value: Any) -> None:
        """Edit one of the root's execution fields (``automaticExecution``, ...)."""
        spec = self._spec(ExecutionControl, json_name)
        setattr(self.control, spec.lcm_name, value)

    @staticmethod
    def _spec(holder: Any, json_name: str) -> Any:
        try:
            return holder.spec(json_name)
        except KeyError:
            names = [spec.json_name for spec in holder.specs]
            close = difflib.get_close_matches(json_name, names, n=1)
            hint = f"did you mean '{close[0]}'?" if close else f"fields: {', '.join(names)}"
            raise BehaviorTreeError(
                f"{holder.__name__} has no field '{json_name}'; {hint}"
            ) from None

    def replace_root(self, definition: NodeDefinition) -> NodeState:
        """Make a new tree of ``definition`` the whole tree (the old nodes go away everywhere)."""
        self._adopt_definitions(definition)
        tree = BehaviorTree(definition, self.role, self._new_id)
        self.tree = tree
        self._locate_new(tree.root, NO_PARENT, 0.0)
        self.root_id = tree.root.id
        self.root_modified = self.root_modified.next(self.id, self.now_s)
        self._refresh_states()
        return tree.root

    def insert(self, definition: NodeDefinition, parent_id: int, index: int) -> NodeState:
        """Add a subtree as child ``index`` of a node."""
        tree = self._tree()
        self._adopt_definitions(definition)
        parent = self.node(parent_id)
        state = tree.insert(definition, parent, index)
        self._locate_new(state, parent_id, self._position_for(parent, state))
        return state

    def remove(self, node_id: int) -> None:
        """Delete a node and everything below it (a tombstone keeps stale copies deleted)."""
        state = self.node(node_id)
        self._tree().remove(state)
        record = self._locations.get(node_id, NodeLocation()).modified.next(self.id, self.now_s)
        self._bury(node_id, record)
        self._refresh_states()

    def move(self, node_id: int, parent_id: int, index: int) -> None:
        """Move a node under ``parent_id`` at ``index`` (counted before the move)."""
        state = self.node(node_id)
        parent = self.node(parent_id)
        self._tree().move(state, parent, index)
        location = self._locations.get(node_id, NodeLocation())
        self._locations[node_id] = location.moved(
            parent_id, self._position_for(parent, state), self.id, self.now_s
        )

    def request_manual_step(self) -> None:
        """Ask the robot to start the next leaf."""
        self.control.manual_step.request()

    def request_failure_reset(self) -> None:
        """Ask the robot to clear every failure flag."""
        self.control.failure_reset.request()

    def request_stop(self) -> None:
        """Ask the robot to stop every executing leaf and pause (automatic execution off)."""
        self.control.stop.request()

    def _tree(self) -> BehaviorTree:
        if self.tree is None:
            raise BehaviorTreeError("this replica has no tree yet; load one or wait for the robot")
        return self.tree

    def _adopt_definitions(self, definition: NodeDefinition) -> None:
        for node in definition.walk():
            node.stamper = self.stamper
            node.stamp_all()

    def _locate_new(self, state: NodeState, parent_id: int, position: float) -> None:
        """Locate a new subtree: its root at ``position``, the rest in their order."""
        record = LastModified().next(self.id, self.now_s)
        self._states[state.id] = state
        self._locations[state.id] = NodeLocation(parent_id, position, record)
        for node in state.walk():
            self._states[node.id] = node
            for index, child in enumerate(node.children):
                self._locations[child.id] = NodeLocation(node.id, float(index), record)

    def _position_for(self, parent: NodeState, state: NodeState) -> float:
        """A position that sorts ``state`` where it now is among ``parent``'s children.

        Between its neighbours' positions; when floating point runs out of room there, every
        sibling is renumbered (a local write of each of their locations).
        """
        siblings = parent.children
        index = siblings.index(state)
        before = self._sibling_position(siblings[index - 1]) if index > 0 else None
        after = self._sibling_position(siblings[index + 1]) if index + 1 < len(siblings) else None
        if before is None:
            return after - 1.0 if after is not None else 0.0
        if after is None:
            return before + 1.0
        middle = (before + after) / 2
        if before < middle < after:
            return middle
        for number, sibling in enumerate(siblings):
            if sibling is not state:
                self._locations[sibling.id] = self._locations[sibling.id].moved(
                    parent.id, float(number), self.id, self.now_s
                )
        return float(index)

    def _sibling_position(self, state: NodeState) -> float:
        return self._locations[state.id].position

    @property
    def tombstone_count(self) -> int:
        """Deletions remembered now."""
        return len(self._tombstones)

    def _forget_old_tombstones(self) -> None:
        horizon_s = self.tombstone_horizon_s
        old = [i for i, since in self._tombstone_since.items() if self.now_s - since > horizon_s]
        for node_id in old:
            record = self._tombstones.pop(node_id)
            del self._tombstone_since[node_id]
            self._forgotten_until_s = max(self._forgotten_until_s, record.timestamp_s)

    def _bury(self, node_id: int, record: LastModified) -> None:
        self._tombstones[node_id] = record
        self._tombstone_since[node_id] = self.now_s
        self._locations.pop(node_id, None)

    def _refresh_states(self) -> None:
        """Forget nodes that left the tree."""
        in_tree = {state.id: state for state in self.tree} if self.tree else {}
        for gone in set(self._states) - set(in_tree):
            self._forget(gone)
        self._states = in_tree

    def _forget(self, node_id: int) -> None:
        for table in (
            self._locations,
            self._peer_types,
            self._sent_hash,
            self._hash_cache,
            self._status_version,
            self._sent_status_version,
            self._last_header,
        ):
            table.pop(node_id, None)  # type: ignore[attr-defined]
        self._needs_full.discard(node_id)
        self._send_full.discard(node_id)
        self._states.pop(node_id, None)

    # ----------------------------------------------------------------------------- receiving

    def receive(self, snapshot: TreeSnapshot) -> None:
        """Queue a peer's snapshot; it is merged by the next ``apply_received``."""
        self._received.append(snapshot)

    def reject(self, error: SyncMessageError) -> None:
        """Count a message the codec refused."""
        self.statistics.received += 1
        self.statistics.reject(error.reason, error.detail)

    def apply_received(self, local_now_s: float) -> None:
        """Merge every queued snapshot, then apply the resulting topology once.

        Args:
            local_now_s: this host's clock, for peer liveness [s].
        """
        received, self._received = self._received, []
        merged = False
        for snapshot in received:
            self.statistics.received += 1
            if snapshot.sender_id == self.id:
                continue  # our own publication, looped back by multicast
            try:
                self._check_sender(snapshot, local_now_s)
            except SyncMessageError as error:
                self.statistics.reject(error.reason, error.detail)
                continue
            if snapshot.sender_id not in self.statistics.peers:
                self._peer_joined = True  # it needs every header to catch up
            self.statistics.heard(
                snapshot.sender_id, int(snapshot.sender_role), snapshot.update_number, local_now_s
            )
            self._merge(snapshot)
            self.statistics.applied += 1
            merged = True
        if merged and self._topology_dirty:
            self._apply_topology()

    def _check_sender(self, snapshot: TreeSnapshot, local_now_s: float) -> None:
        if snapshot.sender_role is not ReplicaRole.ROBOT:
            check_followed_robot(snapshot.sender_id, snapshot.robot_id, self.robot_id)
            return
        if self.role is ReplicaRole.ROBOT:
            raise SyncMessageError(
                "second-robot", f"replica {snapshot.sender_id} claims the robot role"
            )
        if snapshot.sender_id == self.robot_id:
            return
        robot = self.statistics.peers.get(self.robot_id or 0)
        if robot is not None and local_now_s - robot.last_heard_s <= PEER_TIMEOUT_S:
            raise SyncMessageError(
                "second-robot",
                f"replica {snapshot.sender_id} claims the robot role while robot "
                f"{self.robot_id} is online",
            )
        # the first robot, or a new one after ours went silent (a restart): follow it
        if self.robot_id is not None:
            self._reset_tree()
            self.control = ExecutionControl(self.stamper, self.role)
        self.robot_id = snapshot.sender_id

    def _merge(self, snapshot: TreeSnapshot) -> None:
        from_robot = snapshot.sender_role is ReplicaRole.ROBOT
        for name, (value, record) in snapshot.execution.items():
            self.control.merge_field(name, value, record)
        if self.role is ReplicaRole.ROBOT:
            self.control.manual_step.receive(snapshot.sender_id, snapshot.manual_step_requests)
            self.control.failure_reset.receive(snapshot.sender_id, snapshot.failure_reset_requests)
            self.control.stop.receive(snapshot.sender_id, snapshot.stop_requests)
        for node_id, record in snapshot.tombstones.items():
            self._merge_tombstone(node_id, record)
        for header in snapshot.headers:
            self._merge_header(header, snapshot.payloads.get(header.node_id), from_robot)
        if snapshot.root_modified > self.root_modified and (
            snapshot.root_id in self._states or snapshot.root_id in self._peer_types
        ):  # a new root is taken once its header is known: a root of unknown type would leave
            # this replica no tree, for good if its author restarts before the header arrives
            self.root_id, self.root_modified = snapshot.root_id, snapshot.root_modified
            self._topology_dirty = True

    def _merge_tombstone(self, node_id: int, record: LastModified) -> None:
        buried = self._tombstones.get(node_id)
        if buried is not None and buried >= record:
            return
        location = self._locations.get(node_id)
        if location is not None and location.modified > record:
            return  # moved after it was deleted: the move wins
        self._bury(node_id, record)
        self._topology_dirty = True

    def _merge_header(
        self, header: NodeHeader, payload: NodePayload | None, from_robot: bool
    ) -> None:
        """Merge one received header (and its payload, if sent in full).

        A node whose header, payload or requests this changes is marked merged, so that the
        next publication visits it; a header that tells nothing new (most of a complete set)
        marks nothing.
        """
        node_id = header.node_id
        buried = self._tombstones.get(node_id)
        if buried is not None:
            if buried >= header.location.modified:
                self._tombstones_to_send.add(node_id)  # the sender missed the deletion
                return
            del self._tombstones[node_id]  # moved after the deletion: alive again
            self._tombstone_since.pop(node_id, None)
            self._merged.add(node_id)
        location = self._locations.get(node_id)
        if location is None and header.location.modified.timestamp_s <= self._forgotten_until_s:
            # a copy of a node deleted before the horizon, from a replica long away: deleted
            # again with its own record, so that the sender drops it too
            self._bury(node_id, header.location.modified)
            self._tombstones_to_send.add(node_id)
            return
        if location is None or header.location.modified > location.modified:
            self._locations[node_id] = header.location
            self._topology_dirty = True
            self._merged.add(node_id)
        if header.needs_full_data:
            self._send_full.add(node_id)
        state = self._states.get(node_id)
        if state is not None and state.definition.type_byte() != header.type_byte:
            return  # an id reused with another type cannot happen unless ids collide; keep ours
        if payload is not None:
            self._merged.add(node_id)
            if state is None:
                self._peer_types[node_id] = header.type_byte
                self._states[node_id] = state = self._build(node_id, payload.new_definition())
                self._topology_dirty = True
            else:
                merge_field = state.definition.merge_field
                for name, value, record in payload.writes():
                    merge_field(name, value, record)
            if (
                from_robot
                and self.role is ReplicaRole.OPERATOR
                and header.status_version >= self._status_version.get(node_id, -1)
            ):  # an older payload arriving late must not roll the status back
                state.mirror(payload.status)
                self._status_version[node_id] = header.status_version
            self._needs_full.discard(node_id)
            if self.hash_of(node_id) == header.content_hash:
                self._sent_hash[node_id] = header.content_hash  # the peers have this already
        elif state is None:
            if node_id not in self._peer_types:
                self._peer_types[node_id] = header.type_byte
                self._topology_dirty = True
            self._ask_for(node_id)
        elif header.content_hash != self.hash_of(node_id) or (
            from_robot
            and self.role is ReplicaRole.OPERATOR
            and header.status_version != self._status_version.get(node_id, -1)
        ):
            self._ask_for(node_id)

    def _ask_for(self, node_id: int) -> None:
        """Ask the peers for a node's full payload (its next header says so)."""
        if node_id not in self._needs_full:
            self._needs_full.add(node_id)
            self._merged.add(node_id)

    def _build(self, node_id: int, definition: NodeDefinition) -> NodeState:
        definition.stamper = self.stamper
        definition.children = []
        state_class = by_json_type(definition.json_type).state_class
        return state_class(definition, node_id, self.role)

    def _apply_topology(self) -> None:
        """Between ticks: place every node where the merged locations say."""
        self._topology_dirty = False
        known = set(self._states) | set(self._peer_types)
        children_of = resolve_topology(self.root_id, self._locations, known)
        for node_id in children_of:
            if node_id not in self._states:
                # named by the topology before its payload arrived: an empty node of its type,
                # whose never-written fields lose to the payload when it comes
                definition = by_type_byte(self._peer_types[node_id]).definition_class(self.stamper)
                self._states[node_id] = self._build(node_id, definition)
                self._needs_full.add(node_id)
        for gone in set(self._states) - set(children_of):
            self._forget(gone)
        for gone in set(self._locations) - set(children_of):
            self._locations.pop(gone)
        self._peer_types = {
            key: value for key, value in self._peer_types.items() if key in children_of
        }
        self._needs_full &= set(children_of)
        if not children_of:
            self.tree = None
        elif self.tree is None:
            self.tree = BehaviorTree.from_states(
                self._states[self.root_id], children_of, self._states, self.role, self._new_id
            )
        else:
            self.tree.relayout(self._states[self.root_id], children_of, self._states)

    # ----------------------------------------------------------------------------- publishing

    def _nodes_to_visit(
        self, everything: bool, keyframe_slot: int | None
    ) -> tuple[list[NodeState], bool]:
        """The nodes whose header or payload may have changed, depth first, and whether that
        is every node.

        Every node after a change of topology (and for ``everything``); otherwise only the
        nodes whose definition or status changed since the last publication (the tree reports
        them), those a merge touched, those a peer asked for and those in this keyframe slot:
        any other node's header is the one last made, and it has nothing new to send in full.
        """
        tree = self.tree
        if tree is not self._walked:
            self._walked = tree
            self._walked_topology = -1
            self._changed = tree.changes.watch() if tree is not None else set()
        if tree is None:
            self._changed.clear()
            self._merged.clear()
            return [], True
        complete = everything or tree.changes.topology != self._walked_topology
        if complete:
            self._walked_topology = tree.changes.topology
            self._walk = list(tree)
            self._order = {state.id: index for index, state in enumerate(self._walk)}
            self._keyframe_ids = {}
            for state in self._walk:
                self._keyframe_ids.setdefault(state.id % KEYFRAME_TICKS, []).append(state.id)
            visit = self._walk
        else:
            due = self._changed | self._merged | self._send_full
            if keyframe_slot is not None:
                due.update(self._keyframe_ids.get(keyframe_slot, ()))
            order = self._order
            visit = [self._walk[index] for index in sorted(order[i] for i in due if i in order)]
        self._changed.clear()
        self._merged.clear()
        return visit, complete

    def publish(self, utime: int, everything: bool = False) -> TreeSnapshot:
        """This replica's snapshot for this tick; then the update number advances.

        A node goes in full when its definition changed since it was last sent in full, when a
        peer asked for it, or (robot) when its status changed. Every node's header goes out once
        a second and when a peer joins; in between only the headers that changed (a lost one is
        made good by the next complete set, whose hashes show what a peer is missing). The robot
        also sends a rolling keyframe: the nodes whose id falls in this publication's slot of
        ``KEYFRAME_TICKS`` go in full, so every node does once per period without being asked
        (nobody answers a request in a replayed log).

        Args:
            utime: the sender's clock [us].
            everything: send every node in full (the baseline that benchmarks compare against).
        """
        headers, payloads = [], {}
        all_headers = everything or self._peer_joined or self.update_number % ALL_HEADERS_EVERY == 0
        keyframe_slot = (
            self.update_number % KEYFRAME_TICKS if self.role is ReplicaRole.ROBOT else None
        )
        visit, complete = self._nodes_to_visit(everything, keyframe_slot)
        reuse_headers = all_headers and not complete  # the others' headers are the last ones
        for state in visit:
            node_id = state.id
            status_changed = False
            if self.role is ReplicaRole.ROBOT:
                fresh = [field for field in state.fields.values() if getattr(field, "fresh", False)]
                if fresh or node_id not in self._status_version:
                    # one counter for the whole replica, and a new version for a node seen anew:
                    # a node deleted and made again never reuses a version an operator mirrored
                    self._status_count += 1
                    self._status_version[node_id] = self._status_count
                    for field in fresh:
                        field.fresh = False  # type: ignore[union-attr]
                status_changed = self._status_version.get(
                    node_id, 0
                ) != self._sent_status_version.get(node_id)
            digest = self.hash_of(node_id)
            if (
                everything
                or node_id in self._send_full
                or status_changed
                or self._sent_hash.get(node_id) != digest
                or node_id % KEYFRAME_TICKS == keyframe_slot
            ):
                payloads[node_id] = NodePayload(state.definition, state.values())
                self._sent_hash[node_id] = digest
                self._sent_status_version[node_id] = self._status_version.get(node_id, 0)
            header = NodeHeader(
                node_id,
                state.definition.type_byte(),
                self._locations.get(node_id, NodeLocation()),
                digest,
                self._status_version.get(node_id, 0),
                node_id in self._needs_full,
            )
            if not reuse_headers and (
                all_headers or node_id in payloads or self._last_header.get(node_id) != header
            ):
                headers.append(header)
            self._last_header[node_id] = header
        if reuse_headers:
            headers = [self._last_header[state.id] for state in self._walk]
        self._send_full.clear()
        self._peer_joined = False
        self._forget_old_tombstones()
        recent = {
            node_id
            for node_id, since in self._tombstone_since.items()
            if self.now_s - since <= TOMBSTONE_BROADCAST_S
        }
        tombstones = {
            node_id: self._tombstones[node_id]
            for node_id in recent | self._tombstones_to_send
            if node_id in self._tombstones
        }
        self._tombstones_to_send.clear()
        snapshot = TreeSnapshot(
            sender_id=self.id,
            sender_role=self.role,
            update_number=self.update_number,
            utime=utime,
            # without the root node we cannot vouch for the reference: send the empty one
            root_id=self.root_id if self.tree is not None else 0,
            root_modified=self.root_modified if self.tree is not None else LastModified(),
            execution={
                name: (value, self.control.modified(name))
                for name, value in self.control.values().items()
            },
            manual_step_requests=self.control.manual_step.requested,
            failure_reset_requests=self.control.failure_reset.requested,
            stop_requests=self.control.stop.requested,
            all_headers=all_headers,
            headers=headers,
            payloads=payloads,
            tombstones=tombstones,
            robot_id=self.robot_id or 0,
        )
        self.update_number += 1
        return snapshot


def check_followed_robot(sender_id: int, followed_id: int, robot_id: int | None) -> None:
    """Refuse an operator's publication made for another robot than the one followed here.

    Raises:
        SyncMessageError: ``other-robot``, when both follow a robot and not the same one.
    """
    if followed_id and robot_id is not None and followed_id != robot_id:
        raise SyncMessageError(
            "other-robot",
            f"operator {sender_id:x} follows robot {followed_id:x}, this replica robot "
            f"{robot_id:x}",
        )
