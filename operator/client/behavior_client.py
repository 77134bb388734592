"""A headless operator replica: connect to the robot, look, edit, and confirm edits landed."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

from behaviors.fields.last_modified import LastModified
from behaviors.fields.replica_role import ReplicaRole
from behaviors.link.message_signer import MessageSigner
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.nodes.base.node_state import NodeState
from behaviors.sync.replica_link import ReplicaLink
from behaviors.sync.replica_loop import ReplicaLoop
from behaviors.sync.scene_replica import SceneReplica
from behaviors.sync.tree_replica import TreeReplica
from behaviors.sync.tree_snapshot import NodeHeader, NodePayload, TreeSnapshot


class BehaviorClient:
    """An operator replica over LCM, with the waits a command-line tool needs.

    Args:
        lc: the LCM handle (the operator link, or the robot's network).
        monotonic: the local clock [s].
        key: the operator link's key: everything sent is signed with it; None sends plain
            messages, which a robot behind the operator link bridge refuses.

    Attributes:
        robot_changed: called when the replica has gone over to another robot (the old one
            silent, see ``TreeReplica``); what was kept of the old robot's publications is
            dropped first, so that nothing is taken as confirmed by the new one.
    """

    def __init__(
        self, lc: Any, monotonic: Callable[[], float] = time.monotonic, key: bytes | None = None
    ) -> None:
        self.replica = TreeReplica(ReplicaRole.OPERATOR)
        self.scene = SceneReplica(self.replica)
        signer = MessageSigner(key, self.replica.id) if key is not None else None
        self.link = ReplicaLink(lc, self.replica, monotonic, self.scene, signer=signer)
        self.loop = ReplicaLoop(self.link, monotonic=monotonic)
        self.robot_snapshot: TreeSnapshot | None = None
        self.robot_headers: dict[int, NodeHeader] = {}
        self.robot_payloads: dict[int, NodePayload] = {}
        self.robot_tombstones: set[int] = set()
        # a snapshot with only the changed headers can name the root before its children; the
        # tree is whole here once a complete header set has come
        self.robot_headers_complete = False
        self.robot_changed: list[Callable[[], None]] = []
        self.link.snapshot_listeners.append(self._on_snapshot)

    def _on_snapshot(self, snapshot: TreeSnapshot) -> None:
        if snapshot.sender_role is not ReplicaRole.ROBOT or snapshot.sender_id != (
            self.replica.robot_id or snapshot.sender_id
        ):
            return
        if self.robot_snapshot is not None and self.robot_snapshot.sender_id != snapshot.sender_id:
            self._forget_robot()
            for listener in self.robot_changed:
                listener()
        self.robot_snapshot = snapshot
        if snapshot.all_headers:
            self.robot_headers = {}
            self.robot_headers_complete = True
        self.robot_headers.update((header.node_id, header) for header in snapshot.headers)
        self.robot_payloads.update(snapshot.payloads)
        self.robot_tombstones.update(snapshot.tombstones)

    def _forget_robot(self) -> None:
        self.robot_headers, self.robot_payloads, self.robot_tombstones = {}, {}, set()
        self.robot_headers_complete = False

    def synced(self) -> bool:
        """Whether the robot's tree and status are here in full."""
        return (
            self.robot_snapshot is not None
            and self.robot_headers_complete
            and self.replica.tree is not None
            and self.replica.robot_id == self.robot_snapshot.sender_id
            and not self.replica.waiting_for_data
        )

    def wait_for_robot(self, timeout_s: float) -> bool:
        """Tick until the robot's tree is mirrored here; False on timeout."""
        return self.loop.run_until(self.synced, timeout_s)

    def heard_by_robot(self) -> bool:
        """Whether the robot has answered a clock ping sent after this replica's first snapshot.

        The robot handles what it hears in order, so it has then heard this replica too, and
        counts its one-shot requests from there: a request in the first snapshot the robot
        hears from a replica is taken for one made to an earlier robot, and not applied.
        The first ping goes out just before the first snapshot, so a second answered ping
        is the proof.
        """
        pinger = self.link.pinger
        return pinger is not None and pinger.estimator.sample_count >= 2

    def find(self, path: str) -> NodeState:
        """A node by path (``/`` then names below the root joined by ``/``)."""
        assert self.replica.tree is not None
        return self.replica.tree.find(path)

    def set_field(self, path: str, json_name: str, value: Any) -> Callable[[], bool]:
        """Edit a definition field (or, at ``/``, an execution field when the root has none).

        Returns:
            A check that is true once the robot's replica shows the edit.
        """
        node = self.find(path)
        if path.strip("/") == "" and json_name in _names(self.replica.control):
            self.replica.set_execution(json_name, value)
            record = self.replica.control.modified(json_name)
            return lambda: self._robot_execution_record(json_name) >= record
        self.replica.set_field(node.id, json_name, value)
        record = node.definition.modified(json_name)
        return lambda: (
            self._robot_field_record(node.id, json_name) >= record
            or self._robot_hash(node.id) == self.replica.hash_of(node.id)
        )

    def insert(
        self, definition: NodeDefinition, parent_path: str, index: int
    ) -> Callable[[], bool]:
        """Add a subtree; returns a check that the robot has it."""
        state = self.replica.insert(definition, self.find(parent_path).id, index)
        return lambda: state.id in self.robot_headers

    def delete(self, path: str) -> Callable[[], bool]:
        """Delete a node and its subtree; returns a check that the robot no longer has it."""
        node_id = self.find(path).id
        self.replica.remove(node_id)
        return lambda: node_id in self.robot_tombstones

    def move(self, path: str, parent_path: str, index: int) -> Callable[[], bool]:
        """Move a node; returns a check that the robot's child list of the new parent has it."""
        node_id, parent_id = self.find(path).id, self.find(parent_path).id
        self.replica.move(node_id, parent_id, index)
        location = self.replica.location_of(node_id)
        return lambda: (
            node_id in self.robot_headers
            and (self.robot_headers[node_id].location.modified >= location.modified)
        )

    def replace_root(self, definition: NodeDefinition) -> Callable[[], bool]:
        """Make a loaded tree the whole tree; returns a check that the robot runs it."""
        root_id = self.replica.replace_root(definition).id
        return lambda: self.robot_snapshot is not None and self.robot_snapshot.root_id == root_id

    def stop(self) -> Callable[[], bool]:
        """Ask the robot to stop every executing leaf and pause.

        Returns:
            A check that is true once the robot shows it: its own newer record of automatic
            execution, off, and no leaf executing.
        """
        before = self.replica.control.modified("automaticExecution")
        self.replica.request_stop()
        return lambda: self._robot_stopped(before)

    def _robot_stopped(self, before: LastModified) -> bool:
        snapshot, tree = self.robot_snapshot, self.replica.tree
        if snapshot is None or tree is None:
            return False
        automatic, record = snapshot.execution["automaticExecution"]
        return (
            record > before
            and record.writer_id == snapshot.sender_id
            and not automatic
            and not any(
                isinstance(leaf, ActionNodeState) and leaf.is_executing for leaf in tree.leaves()
            )
        )

    def _robot_field_record(self, node_id: int, json_name: str) -> LastModified:
        payload = self.robot_payloads.get(node_id)
        if payload is None:
            return LastModified()
        return payload.definition.modified(json_name)

    def _robot_execution_record(self, json_name: str) -> LastModified:
        if self.robot_snapshot is None:
            return LastModified()
        return self.robot_snapshot.execution[json_name][1]

    def _robot_hash(self, node_id: int) -> int | None:
        header = self.robot_headers.get(node_id)
        return header.content_hash if header is not None else None


def _names(holder: Any) -> set[str]:
    return {spec.json_name for spec in holder.specs}
