"""The behavior scene replicated between the robot and operators."""

from __future__ import annotations

import pytest

from behaviors.errors import BehaviorTreeError, OwnershipError
from behaviors.fields.replica_role import ReplicaRole
from behaviors.sync import scene_message_codec as codec
from behaviors.sync.scene_replica import SceneReplica
from behaviors.sync.sync_message_error import SyncMessageError
from behaviors.sync.tree_replica import TreeReplica
from lcmtypes import behavior_scene_t, heartbeat_t

ROBOT_ID, OPERATOR_A, OPERATOR_B = 11, 22, 33


def scene(role: ReplicaRole, replica_id: int) -> SceneReplica:
    tree = TreeReplica(role, replica_id)
    tree.robot_id = ROBOT_ID
    return SceneReplica(tree)


def exchange(*scenes: SceneReplica, rounds: int = 2) -> None:
    for tick in range(rounds):
        messages = [codec.encode(each.publish(tick)) for each in scenes]
        for data in messages:
            for each in scenes:
                each.receive(codec.decode(data))
        for each in scenes:
            each.apply_received(tick / 30)


@pytest.fixture
def trio() -> tuple[SceneReplica, SceneReplica, SceneReplica]:
    robot = scene(ReplicaRole.ROBOT, ROBOT_ID)
    robot.put("door_panel", object_type="DOOR_PANEL", is_established=True, history_size=7,
              pose={"x": 2.4, "y": 0.4, "z": 1.0, "yawInDegrees": 180.0})
    return robot, scene(ReplicaRole.OPERATOR, OPERATOR_A), scene(ReplicaRole.OPERATOR, OPERATOR_B)


def test_operators_mirror_the_robots_objects_and_status(trio) -> None:
    robot, a, b = trio
    exchange(robot, a, b)
    for operator in (a, b):
        mirrored = operator.objects["door_panel"]
        assert mirrored.values() == robot.objects["door_panel"].values()
        assert mirrored.pose["yawInDegrees"] == 180.0


def test_an_operator_freeze_reaches_the_robot_and_the_other_operator(trio) -> None:
    robot, a, b = trio
    exchange(robot, a, b)
    a.set_field("door_panel", "frozen", True)
    exchange(robot, a, b)
    assert robot.objects["door_panel"].frozen
    assert b.objects["door_panel"].frozen


def test_an_object_the_robot_removes_goes_away_everywhere(trio) -> None:
    robot, a, b = trio
    exchange(robot, a, b)
    robot.remove("door_panel")
    exchange(robot, a, b)
    assert a.objects == {} and b.objects == {}


def test_status_is_written_only_on_the_robot(trio) -> None:
    robot, a, _ = trio
    exchange(robot, a)
    with pytest.raises(OwnershipError):
        a.objects["door_panel"].history_size = 3
    with pytest.raises(BehaviorTreeError, match="written by the robot"):
        a.set_field("door_panel", "historySize", 3)
    with pytest.raises(BehaviorTreeError, match="only the robot"):
        a.put("cup")
    assert robot.objects["door_panel"].history_size == 7


def test_an_operator_cannot_create_objects_on_the_robot(trio) -> None:
    robot, a, _ = trio
    impostor = scene(ReplicaRole.OPERATOR, OPERATOR_A)
    impostor.objects["ghost"] = robot.objects["door_panel"]
    robot.receive(codec.decode(codec.encode(impostor.publish(0))))
    robot.apply_received(0.0)
    assert set(robot.objects) == {"door_panel"}


def test_a_second_robot_is_refused_and_counted(trio) -> None:
    robot, a, _ = trio
    other = scene(ReplicaRole.ROBOT, 99)
    other.put("cup")
    a.receive(codec.decode(codec.encode(other.publish(0))))
    a.apply_received(0.0)
    assert a.objects == {} and a.statistics.rejected["second-robot"] == 1


def test_an_operator_following_another_robot_drops_the_old_robots_objects(trio) -> None:
    robot, a, _ = trio
    exchange(robot, a)
    for _ in range(4):  # the freeze's record far ahead of the next robot's
        a.set_field("door_panel", "frozen", True)
    exchange(robot, a)
    new_robot = SceneReplica(TreeReplica(ReplicaRole.ROBOT, 99))
    new_robot.put("door_panel", object_type="DOOR_PANEL", is_established=True)
    new_robot.receive(codec.decode(codec.encode(a.publish(5))))  # a still follows the old one
    new_robot.apply_received(0.2)
    assert new_robot.statistics.rejected["other-robot"] == 1
    a.tree.robot_id = 99  # the tree replica went over to it (its robot was silent)
    a.apply_received(0.3)  # the tick of the switch, before a publishes again

    exchange(new_robot, a)

    assert a.objects["door_panel"].values() == new_robot.objects["door_panel"].values()
    assert new_robot.objects["door_panel"].frozen is False
    assert a.objects["door_panel"].frozen is False


def test_concurrent_freezes_settle_on_the_same_value_everywhere(trio) -> None:
    robot, a, b = trio
    exchange(robot, a, b)
    a.tree.now_s, b.tree.now_s = 5.0, 6.0
    a.set_field("door_panel", "frozen", True)
    b.set_field("door_panel", "frozen", False)
    exchange(robot, a, b, rounds=3)
    values = {each.objects["door_panel"].frozen for each in (robot, a, b)}
    assert values == {False}  # equal numbers: the later timestamp (b) wins everywhere


def test_bad_scene_bytes_are_refused_with_a_reason() -> None:
    good = scene(ReplicaRole.ROBOT, ROBOT_ID)
    good.put("door_panel")
    data = codec.encode(good.publish(0))
    with pytest.raises(SyncMessageError, match="decode"):
        codec.decode(data[:-3])
    with pytest.raises(SyncMessageError, match="decode"):
        codec.decode(heartbeat_t().encode())
    message = behavior_scene_t.decode(data)
    message.objects[0].confidence = float("nan")
    with pytest.raises(SyncMessageError, match="bad-value"):
        codec.decode(message.encode())
    message = behavior_scene_t.decode(data)
    message.objects.append(message.objects[0])
    message.number_of_objects = 2
    with pytest.raises(SyncMessageError, match="bad-name"):
        codec.decode(message.encode())



def test_an_operator_delete_request_removes_the_object_on_the_robot_and_everywhere(trio) -> None:
    robot, a, b = trio
    exchange(robot, a, b)
    a.request_delete("door_panel")
    assert "door_panel" in a.objects  # an operator only asks; the robot removes
    exchange(robot, a, b, rounds=3)
    assert robot.objects == {} and a.objects == {} and b.objects == {}
    assert robot.deleted_on_request == [("door_panel", OPERATOR_A)]


def test_a_request_still_in_flight_never_deletes_a_new_object_of_that_name(trio) -> None:
    robot, a, b = trio
    exchange(robot, a, b)
    a.request_delete("door_panel")
    robot.receive(codec.decode(codec.encode(a.publish(5))))  # a's request reaches the robot
    robot.apply_received(5 / 30)
    assert "door_panel" not in robot.objects
    robot.tree.now_s += 1.0
    robot.put("door_panel", object_type="DOOR_PANEL", is_established=True)  # seen again
    exchange(robot, a, b, rounds=3)  # a still held the request when this began
    for each in (robot, a, b):
        assert each.objects["door_panel"].delete_requested is False
    assert robot.deleted_on_request == [("door_panel", OPERATOR_A)]


def test_deleting_an_unknown_object_is_refused_naming_the_objects(trio) -> None:
    robot, a, _ = trio
    exchange(robot, a)
    with pytest.raises(BehaviorTreeError, match="no scene object 'door_pnael'; objects: door_pan"):
        a.request_delete("door_pnael")
