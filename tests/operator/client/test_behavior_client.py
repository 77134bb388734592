"""The headless operator replica against a robot replica on memq://, ticked by the test."""

from __future__ import annotations

import lcm
from operator_ui.client.behavior_client import BehaviorClient

from behaviors.fields.replica_role import ReplicaRole
from behaviors.io.behavior_file_loader import BehaviorFileLoader
from behaviors.sync.replica_link import ReplicaLink
from behaviors.sync.tree_replica import TreeReplica


class FakeClock:
    def __init__(self) -> None:
        self.now_s = 10.0

    def __call__(self) -> float:
        return self.now_s


def test_a_snapshot_of_only_changed_nodes_is_not_the_whole_tree() -> None:
    lc, clock = lcm.LCM("memq://"), FakeClock()
    robot = TreeReplica(ReplicaRole.ROBOT, now_s=clock())
    robot.replace_root(BehaviorFileLoader().load("look/LookAround.json").root)
    robot_link = ReplicaLink(lc, robot, clock)
    while robot.publish(0).all_headers:
        pass  # past the first, complete set of headers
    client = BehaviorClient(lc, monotonic=clock)
    # the next has the root, and the nodes of this tick's rolling keyframe slot, if any
    robot.tree.root.log("INFO", "a status change", clock())
    partial = robot.publish(0)
    size = len(list(robot.tree))
    assert not partial.all_headers and len(partial.headers) < size
    robot_link.publish(partial)
    lc.handle_timeout(0)
    client.loop.step()
    assert client.replica.tree is not None and len(list(client.replica.tree)) < size
    assert not client.synced()
    for _ in range(100):  # a complete set comes within a second
        clock.now_s += 0.05  # past the client loop's next tick, so that it never waits
        robot_link.publish(robot.publish(0))
        while lc.handle_timeout(0) > 0:
            pass
        client.loop.step()
        while lc.handle_timeout(0) > 0:
            pass
        robot.apply_received(clock())
        if client.synced():
            break
    assert client.synced() and len(list(client.replica.tree)) == size
