"""Tests of TreeReplica: one robot and operators exchanging real bytes, tick by tick."""

from __future__ import annotations

from typing import Any

import pytest

from behaviors.errors import OwnershipError
from behaviors.fields.replica_role import ReplicaRole
from behaviors.io import BehaviorFileLoader
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.control.action_sequence_definition import ActionSequenceDefinition
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition
from behaviors.sync import tree_message_codec as codec
from behaviors.sync.battery.replica_views import content, execution, shape, status
from behaviors.sync.tree_replica import ALL_HEADERS_EVERY, KEYFRAME_TICKS, TreeReplica
from behaviors.sync.tree_snapshot import TreeSnapshot
from lcmtypes import behavior_tree_t

ROBOT_ID = 0x1111
OPERATOR_A_ID = 0x2222
OPERATOR_B_ID = 0x3333
TICK_S = 1.0 / 30.0


def wire(snapshot: TreeSnapshot) -> TreeSnapshot:
    """What a peer receives: the snapshot through real bytes."""
    return codec.decode(codec.encode(snapshot))


class Cluster:
    """Replicas on a perfect network; each round every replica ticks once, in list order.

    A replica's publication reaches every other replica at once, so a later replica in the list
    merges it in the same round, as on a LAN where ticks are staggered.
    """

    def __init__(self, *replicas: TreeReplica, start_s: float = 1000.0) -> None:
        self.replicas = list(replicas)
        self.now_s = start_s
        self.sent: list[bytes] = []

    def round(self, count: int = 1) -> None:
        for _ in range(count):
            self.now_s += TICK_S
            for replica in list(self.replicas):
                self.tick(replica)

    def tick(self, replica: TreeReplica) -> TreeSnapshot:
        replica.now_s = self.now_s
        replica.apply_received(self.now_s)
        snapshot = replica.publish(round(self.now_s * 1e6))
        data = codec.encode(snapshot)
        self.sent.append(data)
        for peer in self.replicas:
            if peer is not replica:
                peer.receive(codec.decode(data))
        return snapshot


def seq(name: str, *children: Any) -> ActionSequenceDefinition:
    definition = ActionSequenceDefinition(name=name)
    definition.children.extend(children)
    return definition


def wait(name: str, duration_s: float = 1.0) -> WaitActionDefinition:
    return WaitActionDefinition(name=name, wait_duration=duration_s)


def small_tree() -> ActionSequenceDefinition:
    return seq(
        "root",
        seq("P", wait("p1"), wait("p2")),
        seq("Q", wait("q1")),
        wait("r"),
    )


def door_tree() -> Any:
    return BehaviorFileLoader().load("door/DoorTraversal.json").root


def robot() -> TreeReplica:
    return TreeReplica(ReplicaRole.ROBOT, ROBOT_ID, now_s=1000.0)


def operator(replica_id: int = OPERATOR_A_ID) -> TreeReplica:
    return TreeReplica(ReplicaRole.OPERATOR, replica_id, now_s=1000.0)


def by_name(replica: TreeReplica, name: str) -> int:
    matches = [state.id for state in replica.tree or () if state.name == name]
    assert len(matches) == 1, f"{name!r} appears {len(matches)} times"
    return matches[0]


def names(replica: TreeReplica) -> list[tuple[str, list[str]]]:
    return [(state.name, [child.name for child in state.children]) for state in replica.tree or ()]


def assert_converged(first: TreeReplica, *others: TreeReplica) -> None:
    for other in others:
        assert other.root_id == first.root_id
        assert shape(other) == shape(first)
        assert content(other) == content(first)
        assert execution(other) == execution(first)
        assert status(other) == status(first)


@pytest.fixture
def trio() -> tuple[Cluster, TreeReplica, TreeReplica, TreeReplica]:
    """A robot with the small tree and two operators, converged."""
    the_robot, a, b = robot(), operator(OPERATOR_A_ID), operator(OPERATOR_B_ID)
    the_robot.replace_root(small_tree())
    cluster = Cluster(the_robot, a, b)
    cluster.round(3)
    assert_converged(the_robot, a, b)
    return cluster, the_robot, a, b


def test_late_joiner_gets_the_whole_tree_and_status() -> None:
    the_robot = robot()
    the_robot.replace_root(door_tree())
    leaves = the_robot.tree.leaves()
    leaf = leaves[3]
    assert isinstance(leaf, ActionNodeState)
    leaf.is_executing = True
    leaf.elapsed_execution_time = 2.5
    leaves[0].log("INFO", "started", 999.0)
    the_robot.set_execution("nextExecutionIndex", 3)
    cluster = Cluster(the_robot)
    cluster.round(20)  # nobody listening yet
    late = operator()
    cluster.replicas.append(late)

    rounds = 0
    while rounds < 10 and (
        late.tree is None or late.waiting_for_data or content(late) != content(the_robot)
    ):
        cluster.round(1)
        rounds += 1

    assert rounds <= 4, f"the late joiner needed {rounds} ticks"
    assert len(late.tree) == len(the_robot.tree) > 100  # the whole door traversal
    assert_converged(the_robot, late)
    assert late.node(leaf.id).is_executing is True
    assert late.node(leaves[0].id).recent_log_messages[0]["message"] == "started"
    assert late.control.next_execution_index == 3
    assert late.waiting_for_data == set()


def test_operator_field_edit_reaches_the_robot_and_the_other_operator(trio) -> None:
    cluster, the_robot, a, b = trio
    node_id = by_name(a, "p1")

    a.set_field(node_id, "waitDuration", 4.25)
    a.set_field(by_name(a, "P"), "notes", "slow down here")
    a.set_execution("automaticExecution", True)
    cluster.round(2)

    for replica in (the_robot, b):
        assert replica.node(node_id).definition.wait_duration == 4.25
        assert replica.node(by_name(a, "P")).definition.notes == "slow down here"
        assert replica.control.automatic_execution is True
    assert_converged(the_robot, a, b)


def test_robot_field_edit_reaches_every_operator(trio) -> None:
    cluster, the_robot, a, b = trio

    the_robot.set_field(by_name(the_robot, "q1"), "name", "renamed by robot")
    the_robot.set_execution("previewMode", True)
    cluster.round(2)

    assert [by_name(replica, "renamed by robot") for replica in (a, b)] == [
        by_name(the_robot, "renamed by robot")
    ] * 2
    assert a.control.preview_mode is b.control.preview_mode is True
    assert_converged(the_robot, a, b)


def test_two_operators_editing_different_fields_of_one_node_both_keep_their_edit(trio) -> None:
    # merge granularity is one field, not one node
    cluster, the_robot, a, b = trio
    node_id = by_name(a, "p2")

    a.set_field(node_id, "waitDuration", 7.0)
    b.set_field(node_id, "name", "b's name")
    b.set_field(node_id, "notes", "b's notes")
    cluster.round(2)

    for replica in (the_robot, a, b):
        definition = replica.node(node_id).definition
        assert (definition.wait_duration, definition.name, definition.notes) == (
            7.0,
            "b's name",
            "b's notes",
        )
    assert_converged(the_robot, a, b)


def test_same_field_higher_modification_number_wins_even_if_older(trio) -> None:
    cluster, the_robot, a, b = trio
    node_id = by_name(a, "q1")
    a.now_s = b.now_s = cluster.now_s

    a.set_field(node_id, "waitDuration", 1.5)
    a.set_field(node_id, "waitDuration", 2.5)  # number + 2
    b.now_s += 10.0
    b.set_field(node_id, "waitDuration", 9.0)  # number + 1, but later
    winner = a.node(node_id).definition.fields["waitDuration"].modified
    cluster.round(2)

    for replica in (the_robot, a, b):
        field = replica.node(node_id).definition.fields["waitDuration"]
        assert (field.value, field.modified) == (2.5, winner)
    assert_converged(the_robot, a, b)


@pytest.mark.parametrize("reverse", [False, True], ids=["a-first", "b-first"])
def test_same_field_equal_numbers_later_timestamp_wins(trio, reverse: bool) -> None:
    cluster, the_robot, a, b = trio
    if reverse:
        cluster.replicas.reverse()
    node_id = by_name(a, "q1")
    a.now_s, b.now_s = cluster.now_s + 2.0, cluster.now_s + 1.0

    a.set_field(node_id, "name", "a, later")
    b.set_field(node_id, "name", "b, earlier")
    a_record = a.node(node_id).definition.fields["name"].modified
    assert a_record.number == b.node(node_id).definition.fields["name"].modified.number
    cluster.round(2)

    for replica in (the_robot, a, b):
        field = replica.node(node_id).definition.fields["name"]
        assert (field.value, field.modified) == ("a, later", a_record)
    assert_converged(the_robot, a, b)


@pytest.mark.parametrize("reverse", [False, True], ids=["a-first", "b-first"])
def test_same_field_equal_numbers_and_timestamps_higher_writer_id_wins(trio, reverse) -> None:
    cluster, the_robot, a, b = trio
    if reverse:
        cluster.replicas.reverse()
    node_id = by_name(a, "r")
    a.now_s = b.now_s = cluster.now_s + 1.0

    a.set_field(node_id, "waitDuration", 3.0)
    b.set_field(node_id, "waitDuration", 6.0)
    cluster.round(2)

    assert OPERATOR_B_ID > OPERATOR_A_ID
    for replica in (the_robot, a, b):
        field = replica.node(node_id).definition.fields["waitDuration"]
        assert field.value == 6.0
        assert field.modified.writer_id == OPERATOR_B_ID
    assert_converged(the_robot, a, b)


def test_same_execution_field_is_settled_the_same_way_everywhere(trio) -> None:
    cluster, the_robot, a, b = trio
    a.now_s, b.now_s = cluster.now_s + 1.0, cluster.now_s + 3.0

    a.set_execution("nextExecutionIndex", 1)
    b.set_execution("nextExecutionIndex", 2)
    cluster.round(2)

    assert [replica.control.next_execution_index for replica in (the_robot, a, b)] == [2, 2, 2]
    assert_converged(the_robot, a, b)


def test_insert_delete_move_and_reorder_propagate(trio) -> None:
    cluster, the_robot, a, b = trio

    a.insert(seq("N", wait("n1")), by_name(a, "Q"), 1)
    b.remove(by_name(b, "r"))
    cluster.round(2)
    the_robot.move(by_name(the_robot, "p2"), by_name(the_robot, "N"), 0)
    cluster.round(2)
    a.move(by_name(a, "N"), by_name(a, "root"), 0)  # reorder under the root
    b.move(by_name(b, "p1"), by_name(b, "P"), 1)  # reorder: p1 to the end of P (alone now)
    cluster.round(2)

    expected = [
        ("root", ["N", "P", "Q"]),
        ("N", ["p2", "n1"]),
        ("p2", []),
        ("n1", []),
        ("P", ["p1"]),
        ("p1", []),
        ("Q", ["q1"]),
        ("q1", []),
    ]
    for replica in (the_robot, a, b):
        assert names(replica) == expected
    assert_converged(the_robot, a, b)


def test_reorder_within_one_parent_propagates(trio) -> None:
    cluster, the_robot, a, b = trio

    a.move(by_name(a, "r"), by_name(a, "root"), 0)
    a.move(by_name(a, "p2"), by_name(a, "P"), 0)
    cluster.round(2)

    for replica in (the_robot, b):
        assert names(replica)[0] == ("root", ["r", "P", "Q"])
        assert ("P", ["p2", "p1"]) in names(replica)
    assert_converged(the_robot, a, b)


def test_replace_root_propagates_and_old_nodes_go_away(trio) -> None:
    cluster, the_robot, a, b = trio
    old_ids = {state.id for state in the_robot.tree}

    new_root = b.replace_root(BehaviorFileLoader().load("gestures/Wave.json").root)
    cluster.round(2)

    for replica in (the_robot, a, b):
        assert replica.root_id == new_root.id
        assert replica.tree.root.name == "gestures/Wave.json"
        assert not old_ids & {state.id for state in replica.tree}
    assert_converged(the_robot, a, b)


def test_operator_writing_robot_owned_status_raises(trio) -> None:
    _, _, a, _ = trio
    leaf = a.node(by_name(a, "p1"))

    with pytest.raises(OwnershipError):
        leaf.is_executing = True
    with pytest.raises(OwnershipError):
        leaf.log("INFO", "operator log", 1.0)
    assert leaf.is_executing is False


def test_status_written_on_the_robot_reaches_operators(trio) -> None:
    cluster, the_robot, a, b = trio
    leaf = the_robot.node(by_name(the_robot, "q1"))
    assert isinstance(leaf, ActionNodeState)

    leaf.is_executing = True
    leaf.elapsed_execution_time = 0.75
    leaf.log("WARN", "slipping", 1001.0)
    version = the_robot.status_version(leaf.id)
    cluster.round(1)

    for replica in (a, b):
        mirrored = replica.node(leaf.id)
        assert mirrored.is_executing is True
        assert mirrored.elapsed_execution_time == 0.75
        assert mirrored.recent_log_messages[-1]["message"] == "slipping"
        assert replica.status_version(leaf.id) == the_robot.status_version(leaf.id) > version
    leaf.is_executing = False
    leaf.has_failed = True
    cluster.round(1)
    assert a.node(leaf.id).is_executing is False and b.node(leaf.id).has_failed is True
    assert_converged(the_robot, a, b)


def test_manual_steps_from_two_operators_are_applied_once_each(trio) -> None:
    cluster, the_robot, a, b = trio
    step = the_robot.control.manual_step
    assert not step.take()

    a.request_manual_step()
    b.request_manual_step()
    b_snapshot = b.publish(0)
    a_bytes = codec.encode(a.publish(0))
    for _ in range(3):  # duplicated deliveries
        the_robot.receive(codec.decode(a_bytes))
        the_robot.receive(wire(b_snapshot))
    cluster.round(3)
    the_robot.receive(codec.decode(a_bytes))  # a stale copy, late

    cluster.round(2)
    assert [step.take() for _ in range(3)] == [True, True, False]
    cluster.round(5)
    assert not step.take()


def test_failure_reset_requests_are_applied_once(trio) -> None:
    cluster, the_robot, a, _ = trio

    a.request_failure_reset()
    cluster.round(4)

    assert the_robot.control.failure_reset.take()
    assert not the_robot.control.failure_reset.take()


def test_stop_requests_are_applied_once(trio) -> None:
    cluster, the_robot, a, b = trio

    a.request_stop()
    b.request_stop()
    cluster.round(4)

    assert [the_robot.control.stop.take() for _ in range(3)] == [True, True, False]
    cluster.round(4)
    assert not the_robot.control.stop.take()


def test_robot_keeps_its_tree_and_status_when_operators_vanish(trio) -> None:
    cluster, the_robot, a, b = trio
    leaf = the_robot.node(by_name(the_robot, "p2"))
    leaf.is_executing = True
    cluster.round(1)
    before = (shape(the_robot), content(the_robot), status(the_robot), execution(the_robot))

    cluster.replicas = [the_robot]
    cluster.round(90)  # three seconds alone: operators are offline

    assert (shape(the_robot), content(the_robot), status(the_robot), execution(the_robot)) == (
        before
    )
    assert the_robot.statistics.online(cluster.now_s) == []
    leaf.is_executing = False  # still running its own tree
    the_robot.set_field(leaf.id, "waitDuration", 0.5)
    assert the_robot.node(leaf.id).definition.wait_duration == 0.5


def test_restarted_operator_shows_the_robots_current_state(trio) -> None:
    cluster, the_robot, a, b = trio
    cluster.replicas.remove(a)
    leaf = the_robot.node(by_name(the_robot, "q1"))
    leaf.is_executing = True
    the_robot.set_field(leaf.id, "name", "changed while a was down")
    b.insert(wait("from b"), by_name(b, "P"), 0)
    cluster.round(3)

    restarted = operator(0x4444)
    cluster.replicas.append(restarted)
    cluster.tick(restarted)  # its hello: an empty tree
    cluster.tick(the_robot)  # the robot's headers
    restarted.apply_received(cluster.now_s)
    # the whole topology at once, every node flagged "needs full data" (DESIGN §5 Recovery)
    assert shape(restarted) == shape(the_robot)
    assert restarted.waiting_for_data == {state.id for state in the_robot.tree}
    cluster.tick(restarted)  # the requests
    cluster.tick(the_robot)  # the payloads
    restarted.apply_received(cluster.now_s)

    assert restarted.waiting_for_data == set()
    assert restarted.node(leaf.id).is_executing is True
    assert by_name(restarted, "changed while a was down") == leaf.id
    assert_converged(the_robot, restarted, b)


def test_own_echoes_are_ignored() -> None:
    a = operator()
    a.replace_root(small_tree())
    node_id = by_name(a, "p1")
    a.set_field(node_id, "waitDuration", 2.0)
    echo = wire(a.publish(1))
    a.set_field(node_id, "waitDuration", 3.0)
    a.remove(by_name(a, "Q"))
    before = (shape(a), content(a), execution(a))

    a.receive(echo)
    a.receive(echo)
    a.apply_received(5.0)

    assert (shape(a), content(a), execution(a)) == before
    assert a.statistics.applied == 0
    assert a.statistics.peers == {}
    assert a.statistics.lost == a.statistics.out_of_order == 0


def claiming_robot_role(snapshot: TreeSnapshot) -> bytes:
    message = behavior_tree_t.decode(codec.encode(snapshot))
    message.sender_role = int(ReplicaRole.ROBOT)
    return message.encode()


def test_operator_claiming_the_robot_role_is_rejected_and_counted(trio) -> None:
    cluster, the_robot, a, b = trio
    a.replace_root(BehaviorFileLoader().load("gestures/Wave.json").root)
    forged = claiming_robot_role(a.publish(99))
    before = (shape(the_robot), content(the_robot), the_robot.root_id)

    the_robot.receive(codec.decode(forged))
    the_robot.apply_received(cluster.now_s)
    b.receive(codec.decode(forged))  # b follows the robot, which is online
    b.apply_received(cluster.now_s)

    assert the_robot.statistics.rejected["second-robot"] == 1
    assert b.statistics.rejected["second-robot"] == 1
    assert (shape(the_robot), content(the_robot), the_robot.root_id) == before
    assert b.root_id == the_robot.root_id
    assert the_robot.statistics.peers[a.id].role == ReplicaRole.OPERATOR


def test_second_robot_is_rejected_by_the_robot() -> None:
    the_robot, impostor = robot(), TreeReplica(ReplicaRole.ROBOT, 0x9999)
    the_robot.replace_root(small_tree())
    impostor.replace_root(seq("other"))

    the_robot.receive(wire(impostor.publish(1)))
    the_robot.apply_received(0.0)

    assert the_robot.statistics.rejected["second-robot"] == 1
    assert the_robot.tree.root.name == "root"


def keyframe_slot(the_robot: TreeReplica, snapshot: TreeSnapshot) -> set[int]:
    """The robot's nodes that a publication carries in full as its part of the rolling keyframe."""
    if snapshot.sender_role is not ReplicaRole.ROBOT:
        return set()
    slot = snapshot.update_number % KEYFRAME_TICKS
    return {state.id for state in the_robot.tree if state.id % KEYFRAME_TICKS == slot}


def test_idle_publications_carry_only_the_robots_keyframe_slot() -> None:
    the_robot, a, b = robot(), operator(OPERATOR_A_ID), operator(OPERATOR_B_ID)
    the_robot.replace_root(door_tree())
    cluster = Cluster(the_robot, a, b)
    cluster.round(1)
    full_size = len(cluster.sent[0])
    cluster.round(2)
    cluster.sent.clear()

    snapshots = []
    for _ in range(5):
        cluster.now_s += TICK_S
        snapshots += [cluster.tick(replica) for replica in cluster.replicas]

    for snapshot in snapshots:
        if snapshot.sender_role is ReplicaRole.OPERATOR:
            assert snapshot.payloads == {}
        else:
            assert set(snapshot.payloads) == keyframe_slot(the_robot, snapshot)
    assert max(len(data) for data in cluster.sent) < full_size / 5
    assert_converged(the_robot, a, b)


def test_keyframe_sends_every_robot_node_once_per_period() -> None:
    the_robot, a = robot(), operator()
    the_robot.replace_root(door_tree())
    cluster = Cluster(the_robot, a)
    cluster.round(3)

    sent: list[int] = []
    for _ in range(KEYFRAME_TICKS):
        cluster.now_s += TICK_S
        sent += cluster.tick(the_robot).payloads

    assert sorted(sent) == sorted(state.id for state in the_robot.tree)


def test_listener_that_never_publishes_converges_from_the_robots_stream_alone() -> None:
    """A replayed log: nobody answers a request, yet names, fields and status all arrive."""
    the_robot = robot()
    the_robot.replace_root(door_tree())
    the_robot.set_execution("automaticExecution", True)
    leaf = the_robot.tree.leaves()[5]
    assert isinstance(leaf, ActionNodeState)
    leaf.is_executing = True
    cluster = Cluster(the_robot)
    cluster.round(40)
    listener = operator()  # receives, but its publications reach nobody (kept out of the cluster)
    ticks = 0
    while ticks <= KEYFRAME_TICKS + ALL_HEADERS_EVERY and (
        listener.tree is None or listener.waiting_for_data or content(listener) != content(the_robot)
    ):
        cluster.now_s += TICK_S
        listener.receive(wire(cluster.tick(the_robot)))
        listener.now_s = cluster.now_s
        listener.apply_received(cluster.now_s)
        listener.publish(round(cluster.now_s * 1e6))
        ticks += 1

    assert ticks <= KEYFRAME_TICKS + ALL_HEADERS_EVERY, "still missing data after a period"
    assert_converged(the_robot, listener)
    assert all(state.name for state in listener.tree)
    assert listener.control.automatic_execution is True
    assert listener.node(leaf.id).is_executing is True


def test_one_edit_sends_one_payload() -> None:
    the_robot, a = robot(), operator()
    the_robot.replace_root(door_tree())
    cluster = Cluster(the_robot, a)
    cluster.round(3)
    node_id = the_robot.tree.leaves()[10].id

    a.set_field(node_id, "notes", "one edit")
    sent = [cluster.tick(a), cluster.tick(the_robot), cluster.tick(a), cluster.tick(the_robot)]

    beyond_keyframe = [
        sorted(set(snapshot.payloads) - keyframe_slot(the_robot, snapshot)) for snapshot in sent
    ]
    assert beyond_keyframe == [[node_id], [], [], []]
    assert the_robot.node(node_id).definition.notes == "one edit"


# ----------------------------------------------------------------------------- concurrent topology


def test_move_into_a_parent_survives_a_concurrent_insert_under_it(trio) -> None:
    cluster, the_robot, a, b = trio
    moved = by_name(a, "p1")

    a.move(moved, by_name(a, "Q"), 0)
    b.insert(wait("new"), by_name(b, "Q"), 1)
    cluster.round(3)

    assert_converged(the_robot, a, b)
    assert moved in {state.id for state in the_robot.tree}, names(the_robot)


def test_mutual_moves_under_different_parents_keep_both_subtrees() -> None:
    the_robot, a, b = robot(), operator(OPERATOR_A_ID), operator(OPERATOR_B_ID)
    the_robot.replace_root(seq("root", seq("A", seq("X", wait("x1"))), seq("B", seq("Y"))))
    cluster = Cluster(the_robot, a, b)
    cluster.round(3)

    a.move(by_name(a, "X"), by_name(a, "Y"), 0)
    b.move(by_name(b, "Y"), by_name(b, "X"), 0)
    cluster.round(3)

    assert_converged(the_robot, a, b)
    assert {"X", "Y", "x1"} <= {state.name for state in the_robot.tree}, names(the_robot)


def test_concurrent_inserts_under_one_parent_both_survive(trio) -> None:
    cluster, the_robot, a, b = trio
    q = by_name(a, "Q")

    a.insert(wait("from a"), q, 1)
    b.insert(wait("from b"), q, 1)
    the_robot.insert(wait("from robot"), q, 0)
    cluster.round(3)

    assert_converged(the_robot, a, b)
    under_q = [name for name, children in names(the_robot) if name == "Q"]
    assert under_q and {"from a", "from b", "from robot", "q1"} == {
        child.name for child in the_robot.node(q).children
    }


def test_move_and_delete_of_one_node_converge(trio) -> None:
    cluster, the_robot, a, b = trio
    node_id = by_name(a, "p1")
    a.now_s, b.now_s = cluster.now_s + 1.0, cluster.now_s + 2.0

    a.remove(node_id)
    b.move(node_id, by_name(b, "Q"), 0)  # later: the move wins over the deletion
    cluster.round(3)

    assert_converged(the_robot, a, b)
    assert the_robot.node(node_id).parent.name == "Q"


def test_delayed_old_snapshot_does_not_bring_a_deleted_node_back(trio) -> None:
    cluster, the_robot, a, b = trio
    node_id = by_name(a, "P")
    stale = codec.encode(b.publish(round(cluster.now_s * 1e6)))  # b still has P
    a.remove(node_id)
    cluster.round(150)  # five seconds: the deletion is no longer broadcast every tick

    for replica in (the_robot, a, b):
        replica.receive(codec.decode(stale))
    cluster.round(40)

    assert_converged(the_robot, a, b)
    assert node_id not in {state.id for state in the_robot.tree}


def test_deleted_subtree_stays_deleted_when_an_operator_returns_with_it(trio) -> None:
    cluster, the_robot, a, b = trio
    cluster.replicas.remove(b)  # b is cut off, still holding P
    node_id = by_name(a, "P")
    a.remove(node_id)
    cluster.round(150)

    cluster.replicas.append(b)
    cluster.round(40)

    assert_converged(the_robot, a, b)
    assert node_id not in {state.id for state in b.tree}


# ----------------------------------------------------------------------------- regressions


def test_reordered_old_status_payload_does_not_roll_status_back(trio) -> None:
    cluster, the_robot, a, _ = trio
    leaf = the_robot.node(by_name(the_robot, "q1"))
    leaf.is_executing = True
    older = codec.encode(the_robot.publish(1))  # status version n: executing
    leaf.is_executing = False
    leaf.has_failed = True
    newer = codec.encode(the_robot.publish(2))  # status version n + 1: failed

    a.receive(codec.decode(newer))
    a.receive(codec.decode(older))  # arrives late
    a.apply_received(cluster.now_s)
    cluster.tick(the_robot)
    a.apply_received(cluster.now_s)

    mirrored = a.node(leaf.id)
    assert (mirrored.is_executing, mirrored.has_failed) == (False, True)
    assert a.status_version(leaf.id) == the_robot.status_version(leaf.id)


def test_undone_move_puts_the_node_back_in_the_same_order_everywhere() -> None:
    the_robot, a, b = robot(), operator(OPERATOR_A_ID), operator(OPERATOR_B_ID)
    the_robot.replace_root(
        seq("root", seq("P", seq("X"), wait("A"), wait("Y")), seq("Q", wait("q1")))
    )
    cluster = Cluster(the_robot, a, b)
    cluster.round(3)
    x, p, q = by_name(a, "X"), by_name(a, "P"), by_name(a, "Q")
    a.move(x, p, 2)  # A, X, Y
    for _ in range(26):  # bisect between A and its right neighbour: X ends 1 + 2**-27 after A
        a.move(a.node(p).children[2].id, p, 1)
    cluster.round(2)
    assert_converged(the_robot, a, b)

    a.move(x, q, 0)  # X under Q (X's location has the higher number: this move is undone)
    b.move(q, x, 0)  # Q under X, concurrently
    cluster.round(3)

    assert_converged(the_robot, a, b)


# ------------------------------------------------------------------ tombstone horizon


def short_memory(role: ReplicaRole, replica_id: int) -> TreeReplica:
    return TreeReplica(role, replica_id, tombstone_horizon_s=5.0)


def test_tombstones_are_forgotten_after_the_horizon_and_a_late_joiner_converges() -> None:
    the_robot = short_memory(ReplicaRole.ROBOT, ROBOT_ID)
    a = short_memory(ReplicaRole.OPERATOR, OPERATOR_A_ID)
    the_robot.replace_root(small_tree())
    cluster = Cluster(the_robot, a)
    cluster.round(3)
    a.remove(by_name(a, "Q"))
    cluster.round(3)
    assert the_robot.tombstone_count == a.tombstone_count == 1
    cluster.round(int(5.5 / TICK_S))
    assert the_robot.tombstone_count == a.tombstone_count == 0
    late = operator(OPERATOR_B_ID)
    cluster.replicas.append(late)
    cluster.round(5)
    assert_converged(the_robot, a, late)
    assert [name for name, _ in names(late)] == ["root", "P", "p1", "p2", "r"]


def test_a_replica_back_after_the_horizon_does_not_bring_a_deleted_node_back() -> None:
    the_robot = short_memory(ReplicaRole.ROBOT, ROBOT_ID)
    a = short_memory(ReplicaRole.OPERATOR, OPERATOR_A_ID)
    away = short_memory(ReplicaRole.OPERATOR, OPERATOR_B_ID)
    the_robot.replace_root(small_tree())
    cluster = Cluster(the_robot, a, away)
    cluster.round(3)
    cluster.replicas.remove(away)
    the_robot.remove(by_name(the_robot, "r"))
    cluster.round(int(6.0 / TICK_S))
    assert the_robot.tombstone_count == 0
    cluster.replicas.append(away)  # still holding "r"
    cluster.round(40)  # its next header for every node (once a second) shows "r"
    assert_converged(the_robot, a, away)
    assert "r" not in [name for name, _ in names(away)]
    # an edit it makes once back is kept
    away.insert(wait("after coming back"), by_name(away, "P"), 0)
    cluster.round(5)
    assert_converged(the_robot, a, away)
    assert "after coming back" in [name for name, _ in names(the_robot)]


@pytest.mark.slow
def test_tombstones_stay_bounded_over_ten_minutes_of_churn() -> None:
    the_robot, a = robot(), operator(OPERATOR_A_ID)
    the_robot.replace_root(small_tree())
    cluster = Cluster(the_robot, a)
    cluster.round(3)
    most = 0
    for second in range(600):
        a.insert(wait(f"w{second}"), by_name(a, "P"), 0)
        cluster.round(15)
        the_robot.remove(by_name(the_robot, f"w{second}"))
        cluster.round(15)
        most = max(most, the_robot.tombstone_count, a.tombstone_count)
    # one deletion a second, each remembered for the 60 s horizon
    assert most <= 62
    assert_converged(the_robot, a)


def test_changes_made_between_idle_ticks_go_out_in_the_next_publication() -> None:
    the_robot, a = robot(), operator()
    the_robot.replace_root(door_tree())
    cluster = Cluster(the_robot, a)
    cluster.round(ALL_HEADERS_EVERY + 3)  # past a publication of every header: all idle
    leaf = the_robot.tree.leaves()[7]
    assert isinstance(leaf, ActionNodeState)
    edited = a.tree.leaves()[3].id

    leaf.is_executing = True
    a.set_field(edited, "notes", "between idle ticks")
    from_robot, from_operator = cluster.tick(the_robot), cluster.tick(a)

    assert leaf.id in from_robot.payloads and leaf.id in {h.node_id for h in from_robot.headers}
    assert set(from_operator.payloads) == {edited}
    cluster.round(2)
    assert a.node(leaf.id).is_executing is True
    assert the_robot.node(edited).definition.notes == "between idle ticks"


def test_a_publication_of_every_header_after_idle_ticks_carries_the_current_headers() -> None:
    the_robot, a = robot(), operator()
    the_robot.replace_root(door_tree())
    cluster = Cluster(the_robot, a)
    cluster.round(3)
    leaf_id = a.tree.leaves()[2].id
    a.set_field(leaf_id, "notes", "edited")
    cluster.round(3)
    while a.update_number % ALL_HEADERS_EVERY:
        cluster.round(1)

    snapshot = cluster.tick(a)

    assert snapshot.all_headers
    assert [h.node_id for h in snapshot.headers] == [state.id for state in a.tree]
    by_id = {header.node_id: header for header in snapshot.headers}
    assert all(by_id[state.id].content_hash == a.hash_of(state.id) for state in a.tree)
    assert all(by_id[state.id].location == a.location_of(state.id) for state in a.tree)


def test_an_operator_that_goes_over_to_another_robot_takes_its_execution_fields() -> None:
    first, a = robot(), operator()
    first.replace_root(small_tree())
    cluster = Cluster(first, a)
    cluster.round(2)
    for turn in range(5):  # records far ahead of what a fresh robot has
        a.set_execution("automaticExecution", turn % 2 == 0)
    a.set_execution("nextExecutionIndex", 2)
    cluster.round(2)
    assert first.control.automatic_execution is True
    cluster.replicas.remove(first)
    cluster.now_s += 2.0  # the first robot went silent
    second = TreeReplica(ReplicaRole.ROBOT, 0x5555, now_s=cluster.now_s)
    second.replace_root(seq("other", wait("o1")))
    second.set_execution("concurrencyEnabled", False)
    cluster.replicas.append(second)  # it hears the operator before the operator hears it

    cluster.round(4)

    assert second.statistics.rejected["other-robot"] == 1  # that first one, for the old robot
    assert a.robot_id == second.id
    assert execution(a) == execution(second)
    assert second.control.automatic_execution is False
    assert second.control.next_execution_index == 0
    assert second.control.concurrency_enabled is False
    assert_converged(second, a)
    a.set_execution("automaticExecution", True)  # the operator's own later edits still win
    cluster.round(2)
    assert second.control.automatic_execution is True
