"""The operator link bridge on two in-process networks: signed input only, counted refusals."""

from __future__ import annotations

import time
from typing import Any

import lcm
import pytest
from operator_ui.client.behavior_client import BehaviorClient

from behaviors.io.behavior_file_loader import BehaviorFileLoader
from behaviors.io.behavior_library import BehaviorLibrary
from behaviors.link.message_signer import MessageSigner
from behaviors.link.sender_limits import SenderLimits
from behaviors.link.signature_verifier import SignatureVerifier
from lcmtypes import (
    ai2r_command_t,
    channels,
    clock_ping_t,
    footstep_list_t,
    point_cloud_t,
    robot_state_estimate_t,
)
from lcmtypes.guarded_edge import GuardedEdge
from robot.behavior.behavior_host import BehaviorHost
from robot.bridge.operator_bridge import OperatorBridge

KEY = bytes(range(32))
OTHER_KEY = bytes(range(1, 33))
NODE = "/Look left"


class FakeClock:
    def __init__(self) -> None:
        self.now_s = 100.0

    def __call__(self) -> float:
        return self.now_s


class Setup:
    """A robot (behavior host and bridge) on one memq network, operators on another."""

    def __init__(self, limits: SenderLimits | None = None) -> None:
        self.clock = FakeClock()
        self.internal = lcm.LCM("memq://")
        self.link_lc = lcm.LCM("memq://")
        edge = GuardedEdge(self.internal)
        link = GuardedEdge(self.link_lc, rejections=edge.rejections, label="link/")
        self.bridge = OperatorBridge(
            edge, link, SignatureVerifier(KEY), limits=limits, monotonic=self.clock
        )
        root = BehaviorFileLoader(BehaviorLibrary()).load("look/LookAround.json").root
        self.host = BehaviorHost(edge, root, bridge=self.bridge)
        self.host.loop.monotonic = self.clock
        self.host.loop._next_tick_s = self.clock()
        self.clients: list[BehaviorClient] = []

    def client(self, key: bytes | None) -> BehaviorClient:
        client = BehaviorClient(self.link_lc, monotonic=self.clock, key=key)
        self.clients.append(client)
        return client

    def pump(self) -> None:
        for handle in (self.internal, self.link_lc):
            while handle.handle_timeout(0) > 0:
                pass

    def tick(self, ticks: int = 1) -> None:
        for _ in range(ticks):
            self.clock.now_s += 1 / 30
            self.pump()
            snapshot = self.host.loop.step()
            self.bridge.publish_status_if_due(snapshot.utime)
            self.pump()
            for client in self.clients:
                client.loop.step()
            self.pump()

    def robot_value(self) -> Any:
        tree = self.host.replica.tree
        assert tree is not None
        return tree.find(NODE).definition.values()["yawInDegrees"]


@pytest.fixture
def setup() -> Setup:
    return Setup()


def test_a_keyed_operator_edits_the_robot(setup: Setup) -> None:
    client = setup.client(KEY)
    setup.tick(10)
    assert client.synced()
    shown = client.set_field(NODE, "yawInDegrees", 33.0)
    setup.tick(10)
    assert shown() and setup.robot_value() == 33.0
    assert client.link.accepted_by_robot() and client.link.refusals() == []
    assert setup.bridge.forwarded_in > 0 and setup.bridge.forwarded_out > 0


@pytest.mark.parametrize(("key", "reason"), [(None, "unsigned"), (OTHER_KEY, "wrong-key")])
def test_an_operator_without_the_key_changes_nothing_and_is_told_why(
    setup: Setup, key: bytes | None, reason: str
) -> None:
    before = setup.robot_value()
    client = setup.client(key)
    setup.tick(10)
    assert client.synced()  # the robot's tree still comes out to look at
    client.set_field(NODE, "yawInDegrees", 33.0)
    setup.tick(20)
    assert setup.robot_value() == before
    refusals = client.link.refusals()
    assert refusals and {r.reason for r in refusals} == {reason}
    assert setup.host.edge.rejections.of(reason=reason) > 0
    assert not client.link.accepted_by_robot()


def test_a_keyed_operator_stops_execution_and_an_unkeyed_one_cannot(setup: Setup) -> None:
    keyed, unkeyed = setup.client(KEY), setup.client(None)
    setup.tick(10)
    keyed.set_field("/", "automaticExecution", True)
    tree = setup.host.replica.tree
    assert tree is not None
    setup.tick(20)
    running = [leaf for leaf in tree.leaves() if leaf.is_executing]
    assert running and keyed.heard_by_robot() and not unkeyed.heard_by_robot()

    unkeyed.stop()
    setup.tick(20)
    assert [leaf for leaf in tree.leaves() if leaf.is_executing] == running

    shown = keyed.stop()
    setup.tick(10)
    assert shown()
    assert not any(leaf.is_executing for leaf in tree.leaves())
    assert setup.host.replica.control.automatic_execution is False
    # (with no robot state here, holding the neck then fails, saying so)
    assert "stopped: by the operator" in [m["message"] for m in running[0].recent_log_messages]
    root_log = keyed.replica.tree.root.recent_log_messages  # mirrored on the operator
    assert root_log[-1]["message"].startswith("the operator stopped execution: stopped")


@pytest.mark.parametrize("join_after_ticks", range(0, 90, 5))
def test_an_unkeyed_operator_joining_late_is_synced_only_with_the_whole_tree(
    join_after_ticks: int,
) -> None:
    """The robot never hears it join, so its first snapshots carry only changed headers and the
    rolling keyframe's payloads: the client must not call a tree that names some nodes whole.
    (Whether a join time catches the root alone depends on the random node ids, hence many.)"""
    setup = Setup()
    setup.tick(join_after_ticks)
    client = setup.client(None)
    for _ in range(120):
        setup.tick()
        if client.synced():
            break
    assert client.synced()
    robot_tree, client_tree = setup.host.replica.tree, client.replica.tree
    assert robot_tree is not None and client_tree is not None
    assert sorted(s.id for s in client_tree) == sorted(s.id for s in robot_tree)


def test_a_keyed_operator_does_not_pass_on_an_unkeyed_operators_edits(setup: Setup) -> None:
    """Both share the multicast link: the keyed one must not merge the unkeyed one's plain tree
    and scene and resend them signed."""
    import pinocchio as pin

    setup.host.scene.put("Box", object_type="YOLO_ONLY", is_established=True)
    setup.host.context.frames.add("Box", "World", pin.SE3.Identity())
    keyed, unkeyed = setup.client(KEY), setup.client(None)
    setup.tick(10)
    before = setup.robot_value()
    unkeyed.set_field(NODE, "yawInDegrees", before + 21.0)
    unkeyed.scene.request_delete("Box")
    setup.tick(30)
    assert setup.robot_value() == before and "Box" in setup.host.scene.objects
    assert keyed.link.edge.rejections.of(channels.BEHAVIOR_TREE, "unsigned") > 0
    assert keyed.link.edge.rejections.of(channels.BEHAVIOR_SCENE, "unsigned") > 0
    assert keyed.find(NODE).definition.values()["yawInDegrees"] == before


def test_replayed_and_tampered_messages_are_refused(setup: Setup) -> None:
    client = setup.client(KEY)
    captured: list[tuple[str, bytes]] = []
    setup.link_lc.subscribe(
        channels.signed(channels.BEHAVIOR_TREE), lambda c, d: captured.append((c, bytes(d)))
    )
    setup.tick(10)
    client.set_field(NODE, "yawInDegrees", 33.0)
    setup.tick(10)
    replay = list(captured)
    client.set_field(NODE, "yawInDegrees", -12.0)
    setup.tick(10)
    assert setup.robot_value() == -12.0
    for channel, data in replay:
        setup.link_lc.publish(channel, data)
    tampered = bytearray(captured[-1][1])
    tampered[-40] ^= 0xFF  # inside the payload, before the 32-byte mac
    setup.link_lc.publish(captured[-1][0], bytes(tampered))
    setup.tick(5)
    assert setup.robot_value() == -12.0
    rejections = setup.host.edge.rejections
    assert rejections.of("link/SIGNED_BEHAVIOR_TREE", "replayed") >= len(replay)
    assert rejections.of("link/SIGNED_BEHAVIOR_TREE", "bad-signature") == 1


def test_stale_signatures_are_refused_even_with_a_new_sequence(setup: Setup) -> None:
    received: list[Any] = []
    GuardedEdge(setup.internal).subscribe(channels.AI2R_COMMAND, lambda c, m: received.append(m))
    old = MessageSigner(KEY, sender_id=5, wall_clock=lambda: time.time() - 300.0)
    fresh = MessageSigner(KEY, sender_id=6)
    old.publish(setup.link_lc, channels.AI2R_COMMAND, ai2r_command_t())
    fresh.publish(setup.link_lc, channels.AI2R_COMMAND, ai2r_command_t())
    setup.pump()
    setup.pump()
    assert len(received) == 1
    assert setup.host.edge.rejections.of(reason="stale") == 1


def test_ai2r_commands_and_footsteps_cross_only_signed(setup: Setup) -> None:
    received: list[str] = []
    edge = GuardedEdge(setup.internal)
    for channel in (channels.AI2R_COMMAND, channels.CONTROLLER_FOOTSTEPS):
        edge.subscribe(channel, lambda c, m: received.append(c))
    signer = MessageSigner(KEY, sender_id=9)
    signer.publish(setup.link_lc, channels.AI2R_COMMAND, ai2r_command_t())
    signer.publish(setup.link_lc, channels.CONTROLLER_FOOTSTEPS, footstep_list_t())
    setup.link_lc.publish(channels.AI2R_COMMAND, ai2r_command_t().encode())
    setup.link_lc.publish(channels.CONTROLLER_FOOTSTEPS, footstep_list_t().encode())
    # a signed message whose inner bytes are of another type for the channel
    signer.publish(setup.link_lc, channels.CONTROLLER_FOOTSTEPS, ai2r_command_t())
    setup.pump()
    setup.pump()
    assert sorted(received) == [channels.AI2R_COMMAND, channels.CONTROLLER_FOOTSTEPS]
    rejections = setup.host.edge.rejections
    assert rejections.of(reason="unsigned") == 2 and rejections.of(reason="wrong-type") == 1


def test_a_flooding_sender_is_limited_and_others_still_get_through() -> None:
    setup = Setup(SenderLimits(messages_per_s=100.0, burst_s=1.0))
    pings: list[int] = []
    GuardedEdge(setup.internal).subscribe(
        channels.CLOCK_PING, lambda c, m: pings.append(m.sender_id)
    )
    flood, calm = MessageSigner(KEY, sender_id=1), MessageSigner(KEY, sender_id=2)
    for sequence in range(1000):
        ping = clock_ping_t()
        ping.sender_id, ping.sequence = 1, sequence
        flood.publish(setup.link_lc, channels.CLOCK_PING, ping)
    ping = clock_ping_t()
    ping.sender_id = 2
    calm.publish(setup.link_lc, channels.CLOCK_PING, ping)
    setup.pump()
    setup.pump()
    assert pings.count(1) == 100 and pings.count(2) == 1
    assert setup.host.edge.rejections.of(reason="rate-limited") == 900


def test_robot_state_goes_out_rate_limited(setup: Setup) -> None:
    out: list[int] = []
    setup.link_lc.subscribe(channels.ROBOT_STATE, lambda c, d: out.append(len(d)))
    for k in range(500):
        state = robot_state_estimate_t()
        state.utime = k
        setup.internal.publish(channels.ROBOT_STATE, state.encode())
        setup.clock.now_s += 0.002
        setup.pump()
    setup.pump()
    assert 29 <= len(out) <= 31  # one second of robot state at 30 Hz


def test_point_clouds_go_out_rate_limited_and_cut_to_a_bounded_size() -> None:
    setup = Setup()
    setup.bridge.max_cloud_points = 1000
    out: list[point_cloud_t] = []
    setup.link_lc.subscribe(channels.POINT_CLOUD, lambda c, d: out.append(point_cloud_t.decode(d)))
    cloud = point_cloud_t()
    cloud.frame_name, cloud.num_points, cloud.colors_size = "world", 5000, 0
    cloud.x = cloud.y = cloud.z = [float(index) for index in range(5000)]
    for k in range(20):  # 4 Hz for 5 s
        cloud.utime = k
        setup.internal.publish(channels.POINT_CLOUD, cloud.encode())
        setup.clock.now_s += 0.25
        setup.pump()
    assert len(out) == 5  # one a second
    assert {message.num_points for message in out} == {1000}
    assert out[0].x[:2] == (0.0, 5.0)
    setup.clock.now_s += 1.0
    setup.internal.publish(channels.POINT_CLOUD, cloud.encode()[:-7])  # not a whole cloud
    setup.pump()
    assert len(out) == 5 and setup.host.edge.rejections.of(reason="bad-cloud") == 1


def test_an_operator_deletes_a_scene_object_signed_and_the_robot_drops_its_frame(
    setup: Setup,
) -> None:
    import pinocchio as pin

    scene, frames = setup.host.scene, setup.host.context.frames
    scene.put("Box", object_type="YOLO_ONLY", is_established=True)
    frames.add("Box", "World", pin.SE3.Identity())
    unkeyed = setup.client(None)
    setup.tick(10)
    unkeyed.scene.request_delete("Box")
    setup.tick(10)
    assert "Box" in scene.objects and frames.has("Box")  # refused: it was not signed
    setup.clients.remove(unkeyed)
    keyed = setup.client(KEY)
    setup.tick(10)
    assert keyed.scene.objects["Box"].delete_requested is False
    keyed.scene.request_delete("Box")
    setup.tick(10)
    assert "Box" not in scene.objects and not frames.has("Box")
    assert "Box" not in keyed.scene.objects
    assert scene.deleted_on_request == []  # the host took it
