"""The headless operator replica going over from one robot to the next on one network."""

from __future__ import annotations

import lcm
from operator_ui.app.app_context import AppContext
from operator_ui.app.message_inbox import MessageInbox
from operator_ui.client.behavior_client import BehaviorClient

from behaviors.io.behavior_file_loader import BehaviorFileLoader
from behaviors.io.behavior_library import BehaviorLibrary
from robot.behavior.behavior_host import BehaviorHost


class FakeClock:
    def __init__(self) -> None:
        self.now_s = 100.0

    def __call__(self) -> float:
        return self.now_s


class Network:
    """Robots (behavior hosts) and an operator client on one in-process network."""

    def __init__(self) -> None:
        self.clock = FakeClock()
        self.lc = lcm.LCM("memq://")
        self.robots: list[BehaviorHost] = []
        self.client = BehaviorClient(self.lc, monotonic=self.clock)

    def start_robot(self, tree: str) -> BehaviorHost:
        root = BehaviorFileLoader(BehaviorLibrary()).load(tree).root
        host = BehaviorHost(self.lc, root)
        host.loop.monotonic = self.clock
        host.loop._next_tick_s = self.clock()
        self.robots.append(host)
        return host

    def pump(self) -> None:
        while self.lc.handle_timeout(0) > 0:
            pass

    def tick(self, ticks: int = 1) -> None:
        for _ in range(ticks):
            self.clock.now_s += 1 / 30
            self.pump()
            self.client.loop.step()  # the operator first: robots hear it before it hears them
            self.pump()
            for host in self.robots:
                host.loop.step()
            self.pump()


def test_an_operator_going_over_to_another_robot_takes_its_tree_fields_and_scene() -> None:
    network = Network()
    first = network.start_robot("look/LookAround.json")
    first.scene.put("Box", object_type="YOLO_ONLY", is_established=True)
    client = network.client
    switches: list[int] = []
    client.robot_changed.append(lambda: switches.append(client.replica.robot_id or 0))
    network.tick(10)
    assert client.synced() and client.replica.robot_id == first.replica.id
    for turn in range(4):  # records far ahead of what a fresh robot holds
        client.set_field("/", "automaticExecution", turn % 2 == 1)
        client.scene.set_field("Box", "frozen", turn % 2 == 0)
        network.tick(2)
    client.set_field("/", "automaticExecution", False)
    network.tick(3)
    assert first.scene.objects["Box"].frozen is False
    old_payloads = set(client.robot_payloads)
    app = AppContext.create(
        client, MessageInbox(client.link.edge, network.clock), BehaviorLibrary(), network.clock
    )
    app.write_field(0, "nextExecutionIndex", 2)  # never confirmed: the robot stops first
    assert app.pending.any_pending()

    network.robots.remove(first)  # the first robot stops
    network.clock.now_s += 2.0
    second = network.start_robot("gestures/Wave.json")
    second.scene.put("Box", object_type="YOLO_ONLY", is_established=True)
    second.replica.set_execution("concurrencyEnabled", False)
    network.tick(45)  # the operator waits a second of silence before it follows another robot

    assert switches == [second.replica.id]
    assert not app.pending.any_pending() and not app.pending.lost
    assert client.synced() and client.replica.robot_id == second.replica.id
    assert client.replica.tree.root.name == second.replica.tree.root.name
    assert client.replica.control.values() == second.replica.control.values()
    assert second.replica.control.concurrency_enabled is False
    assert second.replica.control.automatic_execution is False
    assert not old_payloads & set(client.robot_payloads)
    assert client.scene.objects["Box"].frozen is False
    assert second.scene.objects["Box"].frozen is False
    shown = client.set_field("/", "nextExecutionIndex", 1)  # and edits reach the new robot
    network.tick(5)
    assert shown() and second.replica.control.next_execution_index == 1
