"""One replica of the behavior scene, riding on the tree replica's identity and robot."""

from __future__ import annotations

from typing import Any

from behaviors.errors import BehaviorTreeError
from behaviors.fields.last_modified import LastModified
from behaviors.fields.replica_role import ReplicaRole
from behaviors.scene.scene_object import SceneObject
from behaviors.sync.scene_snapshot import SceneSnapshot
from behaviors.sync.sync_message_error import SyncMessageError
from behaviors.sync.sync_statistics import SyncStatistics
from behaviors.sync.tree_replica import TreeReplica, check_followed_robot

REMEMBERED_REMOVALS = 1000
"""How many removed objects' delete-request records the robot keeps (the oldest go first)."""


class SceneReplica:
    """The behavior scene on the robot or an operator, merged with the same field rules.

    The robot owns the scene: it creates, updates and removes objects and writes their status;
    operators mirror its object set and status. Bidirectional fields (``frozen``,
    ``deleteRequested``) are merged by their last-modified records both ways. An operator
    deletes an object by requesting it (``request_delete``): the robot's replica removes the
    object as soon as it holds the request, and says so in ``deleted_on_request``. A new object
    on the robot continues the ``deleteRequested`` record of the last removed object of its name
    with a write of False, newer than any request for that object, so a request still in
    flight never deletes its successor. A scene holds tens of objects, so every publication
    carries all of them. An operator whose tree goes over to another robot drops the old
    robot's objects and their records; it names the robot it follows in each publication, and
    the robot ignores an operator that follows another one (``other-robot``).

    Attributes:
        deleted_on_request: (name, requesting writer id) of each object the robot removed on
            request, for the robot's host to take (its frame goes too) and clear.

    Args:
        tree: the tree replica of the same process (its id, role, clock and robot).
    """

    def __init__(self, tree: TreeReplica) -> None:
        self.tree = tree
        self.objects: dict[str, SceneObject] = {}
        self.statistics = SyncStatistics()
        self.update_number = 0
        self.deleted_on_request: list[tuple[str, int]] = []
        self._removed_requests: dict[str, LastModified] = {}
        self._received: list[SceneSnapshot] = []
        self._robot_id = tree.robot_id  # the robot whose objects these are

    @property
    def role(self) -> ReplicaRole:
        """The replica's role."""
        return self.tree.role

    def put(self, name: str, **status: Any) -> SceneObject:
        """Robot: create an object or update its status (keyword names as in Python)."""
        if self.role is not ReplicaRole.ROBOT:
            raise BehaviorTreeError("only the robot adds scene objects; operators mirror them")
        scene_object = self.objects.get(name)
        if scene_object is None:
            scene_object = self.objects[name] = SceneObject(self.tree.stamper, self.role)
            former = self._removed_requests.pop(name, None)
            if former is not None:  # outdo requests for the former object still in flight
                scene_object.merge_field("deleteRequested", True, former)
                scene_object.delete_requested = False
        for attribute, value in status.items():
            setattr(scene_object, attribute, value)
        return scene_object

    def remove(self, name: str) -> None:
        """Robot: remove an object."""
        if self.role is not ReplicaRole.ROBOT:
            raise BehaviorTreeError("only the robot removes scene objects")
        self._forget(name)

    def _forget(self, name: str) -> None:
        scene_object = self.objects.pop(name, None)
        if scene_object is not None:
            self._removed_requests[name] = scene_object.modified("deleteRequested")
            while len(self._removed_requests) > REMEMBERED_REMOVALS:
                del self._removed_requests[next(iter(self._removed_requests))]

    def set_field(self, name: str, json_name: str, value: Any) -> None:
        """Edit a bidirectional field of an object (``frozen``)."""
        scene_object = self.objects.get(name)
        if scene_object is None:
            raise BehaviorTreeError(
                f"no scene object '{name}'; objects: {', '.join(sorted(self.objects)) or 'none'}"
            )
        spec = scene_object.spec(json_name)
        if spec.owned_by_robot:
            raise BehaviorTreeError(f"{json_name} is written by the robot's scene, not by hand")
        setattr(scene_object, spec.lcm_name, value)

    def request_delete(self, name: str) -> None:
        """Operator: ask the robot to delete an object (it leaves every replica once it does)."""
        self.set_field(name, "deleteRequested", True)
        self._honor_delete_requests()

    def receive(self, snapshot: SceneSnapshot) -> None:
        """Queue a peer's scene; it is merged by the next ``apply_received``."""
        self._received.append(snapshot)

    def reject(self, error: SyncMessageError) -> None:
        """Count a message the codec refused."""
        self.statistics.received += 1
        self.statistics.reject(error.reason, error.detail)

    def apply_received(self, local_now_s: float) -> None:
        """Merge the queued scenes."""
        if self.role is ReplicaRole.OPERATOR and self.tree.robot_id != self._robot_id:
            # the tree follows another robot now: the old one's objects and their records go
            self.objects = {}
            self._robot_id = self.tree.robot_id
        received, self._received = self._received, []
        for snapshot in received:
            self.statistics.received += 1
            if snapshot.sender_id == self.tree.id:
                continue
            if snapshot.sender_role is ReplicaRole.ROBOT and (
                self.role is ReplicaRole.ROBOT or snapshot.sender_id != self.tree.robot_id
            ):
                self.statistics.reject(
                    "second-robot", f"replica {snapshot.sender_id} is not the robot followed"
                )
                continue
            if snapshot.sender_role is ReplicaRole.OPERATOR:
                try:
                    check_followed_robot(snapshot.sender_id, snapshot.robot_id, self.tree.robot_id)
                except SyncMessageError as error:
                    self.statistics.reject(error.reason, error.detail)
                    continue
            self.statistics.heard(
                snapshot.sender_id, int(snapshot.sender_role), snapshot.update_number, local_now_s
            )
            self._merge(snapshot)
            self.statistics.applied += 1
        self._honor_delete_requests()

    def _honor_delete_requests(self) -> None:
        if self.role is not ReplicaRole.ROBOT:
            return
        for name, scene_object in list(self.objects.items()):
            if scene_object.delete_requested:
                writer_id = scene_object.modified("deleteRequested").writer_id
                self._forget(name)
                self.deleted_on_request.append((name, writer_id))

    def _merge(self, snapshot: SceneSnapshot) -> None:
        from_robot = snapshot.sender_role is ReplicaRole.ROBOT
        if from_robot:
            for gone in set(self.objects) - set(snapshot.objects):
                del self.objects[gone]
        for name, (values, records) in snapshot.objects.items():
            scene_object = self.objects.get(name)
            if scene_object is None:
                if not from_robot:
                    continue  # only the robot makes objects
                scene_object = self.objects[name] = SceneObject(self.tree.stamper, self.role)
            for json_name, record in records.items():
                scene_object.merge_field(json_name, values[json_name], record)
            if from_robot:
                for spec in scene_object.specs:
                    if spec.owned_by_robot:
                        scene_object.fields[spec.json_name].value = values[spec.json_name]

    def publish(self, utime: int) -> SceneSnapshot:
        """This replica's scene for this tick; then the update number advances."""
        snapshot = SceneSnapshot(
            self.tree.id,
            self.role,
            self.update_number,
            utime,
            {
                name: (
                    scene_object.values(),
                    {
                        spec.json_name: scene_object.modified(spec.json_name)
                        for spec in scene_object.specs
                        if not spec.owned_by_robot
                    },
                )
                for name, scene_object in self.objects.items()
            },
            self.tree.robot_id or 0,
        )
        self.update_number += 1
        return snapshot
