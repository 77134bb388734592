"""The simulated network: delivery, loss, duplication, and one decode shared by its receivers."""

from __future__ import annotations

import random

from behaviors.fields.bidirectional_field import BidirectionalField
from behaviors.fields.replica_role import ReplicaRole
from behaviors.io import BehaviorFileLoader
from behaviors.sync import tree_message_codec as codec
from behaviors.sync.battery import SimulatedNetwork
from behaviors.sync.battery.replica_views import content, status
from behaviors.sync.sync_message_error import SyncMessageError
from behaviors.sync.tree_replica import TreeReplica


def network(max_delay: int = 0) -> tuple[SimulatedNetwork[str], list[bytes]]:
    decoded: list[bytes] = []

    def decode(data: bytes) -> str:
        decoded.append(data)
        if data == b"bad":
            raise SyncMessageError("truncated", "bad bytes")
        return data.decode()

    net = SimulatedNetwork(random.Random(1), max_delay, decode)
    net.echo = 0.0
    for name in ("a", "b", "c"):
        net.attach(name)
    return net, decoded


def test_a_reliable_network_delivers_each_publication_once_to_every_other_receiver() -> None:
    net, decoded = network()
    net.send("a", b"hello", 0)

    assert net.due("a", 0) == []
    assert [p.decoded() for p in net.due("b", 0)] == ["hello"]
    assert [p.decoded() for p in net.due("c", 0)] == ["hello"]
    assert decoded == [b"hello"]  # decoded once for both receivers
    assert net.in_flight() == 0


def test_delays_hold_deliveries_back_and_loss_drops_them() -> None:
    net, _ = network(max_delay=3)
    net.detach("c")
    for tick in range(50):
        net.send("a", f"{tick}".encode(), tick)
    arrived = [p.decoded() for tick in range(60) for p in net.due("b", tick)]
    assert sorted(arrived, key=int) == [f"{tick}" for tick in range(50)]
    assert arrived != sorted(arrived, key=int)  # reordered

    net.loss = 1.0
    net.send("a", b"gone", 60)
    assert net.due("b", 100) == [] and net.in_flight() == 0


def test_duplication_delivers_twice_and_a_bad_message_fails_for_every_receiver() -> None:
    net, decoded = network()
    net.duplication = 1.0
    net.send("a", b"bad", 0)
    deliveries = net.due("b", 0) + net.due("c", 0)

    assert len(deliveries) == 4
    for publication in deliveries:
        try:
            publication.decoded()
        except SyncMessageError as error:
            assert error.reason == "truncated"
        else:
            raise AssertionError("a bad message decoded")
    assert decoded == [b"bad"]


def test_receivers_of_one_decoded_snapshot_keep_nothing_of_it_mutable() -> None:
    # what makes one decode per publication equal to one per receiver: a replica copies what it
    # keeps, so an edit on one receiver, or on the snapshot itself, never reaches another
    robot = TreeReplica(ReplicaRole.ROBOT, 1, 100.0)
    robot.replace_root(BehaviorFileLoader().load("door/RightPullDoor.json").root)
    snapshot = codec.decode(codec.encode(robot.publish(0, everything=True)))
    first, second = TreeReplica(ReplicaRole.OPERATOR, 2, 5.0), TreeReplica(ReplicaRole.OPERATOR, 3)
    first.receive(snapshot)
    first.apply_received(5.0)
    assert first.tree is not None and content(first) == content(robot)
    node_id = first.tree.root.id
    first.now_s = 200.0
    first.set_field(node_id, "name", "edited on the first operator")

    second.receive(snapshot)
    second.apply_received(0.0)
    assert content(second) == content(robot) and status(second) == status(robot)

    kept = content(second), status(second)
    for payload in snapshot.payloads.values():
        for name in payload.definition.fields:
            payload.definition.fields[name] = BidirectionalField("changed in the snapshot")
        payload.status.clear()
    assert (content(second), status(second)) == kept
