"""Tick-by-tick tests of the AI2R executor: goto requests, rejections, status and repeats."""

from __future__ import annotations

from typing import Any

import pytest

from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.base.common_values import POSE
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.nodes.scene.scene_object_definition import SCENE_OBJECT
from behaviors.registry.node_registry import by_json_type
from behaviors.sync.scene_replica import SceneReplica
from behaviors.sync.tree_replica import TreeReplica
from lcmtypes import ai2r_command_t, ai2r_status_t, channels
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.root_executor import RootExecutor
from robot.behavior.scene.ai2r_node_executor import MAX_FAILURES, AI2RNodeExecutor
from tests.robot.behavior.motion.conftest import robot_frames

TICK_S = 0.1
CUP = {**SCENE_OBJECT.default(), "objectName": "Cup"}  # a detected object no one perceives


def node(kind: str, name: str, *children: NodeDefinition, **fields: object) -> NodeDefinition:
    definition = by_json_type(kind + "Definition").definition_class(name=name, **fields)
    definition.children.extend(children)
    return definition


def wait(name: str, seconds: float = 0.25) -> NodeDefinition:
    return node("WaitAction", name, wait_duration=seconds)


def behavior(name: str, *leaves: NodeDefinition) -> NodeDefinition:
    return node("ActionSequence", name, node("CheckpointNode", f"{name} start"), *leaves)


def ai2r_tree(**fields: object) -> NodeDefinition:
    """An AI2R root with three behaviors; Place has a second checkpoint half way."""
    return node(
        "AI2RNode",
        "reasoning",
        behavior("Pick", wait("pick 1"), wait("pick 2")),
        behavior("Place", wait("place 1"), node("CheckpointNode", "Release"), wait("place 2")),
        behavior("Inspect", node("SceneAction", "look", timeout=0.2, scene_object_definition=CUP)),
        **fields,
    )


def command(*targets: str, repeat: int = 1, request_id: int = 1, node_name: str = "") -> Any:
    message = ai2r_command_t()
    message.request_id = request_id
    message.ai2r_node_name = node_name
    message.targets = list(targets)
    message.num_targets = len(targets)
    message.repeat_count = repeat
    return message


class Runner:
    """The robot replica's tree and root executor, ticked in robot time with AI2R commands."""

    def __init__(self, root: NodeDefinition, automatic: bool = False) -> None:
        self.replica = TreeReplica(ReplicaRole.ROBOT, replica_id=1)
        self.replica.replace_root(root)
        self.control = self.replica.control
        self.control.automatic_execution = automatic
        self.control.concurrency_enabled = True
        assert self.replica.tree is not None
        self.tree = self.replica.tree
        self.executor = RootExecutor(self.tree, self.control)
        self.context = ExecutionContext(frames=robot_frames(), scene=SceneReplica(self.replica))
        self.statuses: list[Any] = []

    @property
    def ai2r(self) -> AI2RNodeExecutor:
        executor = self.executor.executors[self.tree.root.id]
        assert isinstance(executor, AI2RNodeExecutor)
        return executor

    def tick(self, count: int = 1, commands: tuple[Any, ...] = ()) -> None:
        for _ in range(count):
            self.context.ai2r_commands = list(commands)
            commands = ()
            self.executor.tick(self.context)
            for channel, message in self.context.outbox:
                assert channel == channels.AI2R_STATUS
                self.statuses.append(ai2r_status_t.decode(message.encode()))
            self.context.outbox.clear()
            self.context.now_s += TICK_S

    def send(self, *messages: Any) -> None:
        self.tick(commands=messages)

    def run(self, limit: int = 300) -> None:
        """Tick until automatic execution stops, nothing executes and no run is in progress."""
        for _ in range(limit):
            self.tick()
            if not (
                self.control.automatic_execution
                or self.executor.executing
                or self.ai2r.behavior_in_progress
            ):
                return
        raise AssertionError(f"still running after {limit} ticks")

    def started(self) -> list[str]:
        return [leaf.name for event, leaf in self.executor.events if event == "started"]

    def next_leaf(self) -> str:
        return self.executor.leaves[self.executor.next_index].name

    def status(self) -> Any:
        return self.statuses[-1]


def test_a_goto_request_moves_the_next_leaf_and_runs_that_behavior_only() -> None:
    runner = Runner(ai2r_tree())
    runner.tick(3)
    assert runner.next_leaf() == "Pick start" and runner.started() == []
    runner.send(command("Place"))
    assert runner.control.automatic_execution is True
    assert runner.started() == ["Place start", "place 1"]
    runner.run()
    assert runner.started() == ["Place start", "place 1", "Release", "place 2"]
    assert runner.control.automatic_execution is False
    assert runner.next_leaf() == "Inspect start"  # stopped at the end of Place
    assert runner.ai2r.state.last_goto_request == "Place"
    assert runner.ai2r.state.goto_request_count == 1
    runner.tick()
    assert runner.status().behavior_in_progress == ""


def test_a_goto_to_a_checkpoint_runs_from_it_to_the_end_of_its_behavior() -> None:
    runner = Runner(ai2r_tree())
    runner.send(command("Release"))
    runner.run()
    assert runner.started() == ["Release", "place 2"]


def test_an_unknown_target_is_rejected_naming_it_and_changes_nothing() -> None:
    runner = Runner(ai2r_tree())
    runner.tick()
    index_before = runner.executor.next_index
    runner.send(command("Plcae", request_id=7))
    status = runner.status()
    assert status.last_request_id == 7 and not status.last_request_accepted
    assert status.last_request_error == (
        "unknown goto target 'Plcae'; valid: Pick, Place, Inspect, "
        "Pick start, Place start, Release, Inspect start"
    )
    assert status.requests_rejected == 1 and status.requests_accepted == 0
    assert runner.executor.next_index == index_before
    assert runner.control.automatic_execution is False
    assert runner.started() == []
    assert runner.ai2r.state.goto_request_count == 0
    last_log = runner.ai2r.state.recent_log_messages[-1]
    assert last_log["level"] == "WARN" and "'Plcae'" in last_log["message"]


def test_a_rejected_request_leaves_the_run_in_progress_alone() -> None:
    runner = Runner(ai2r_tree())
    runner.send(command("Pick", repeat=2))
    runner.send(command("Nowhere", request_id=2))
    assert runner.status().behavior_in_progress == "Pick"
    runner.run()
    assert runner.started().count("pick 2") == 2


def test_an_empty_or_negative_request_is_rejected() -> None:
    runner = Runner(ai2r_tree())
    runner.send(command())
    assert runner.status().last_request_error.startswith("no target given; valid targets: Pick")
    runner.send(command("Pick", repeat=-1))
    assert runner.status().last_request_error == "repeat count -1 is negative"
    assert runner.started() == []


def test_a_command_for_another_ai2r_node_is_ignored() -> None:
    runner = Runner(ai2r_tree())
    runner.send(command("Pick", node_name="someone else"))
    assert runner.started() == [] and runner.ai2r.requests_accepted == 0
    runner.send(command("Pick", node_name="reasoning"))
    assert runner.started() == ["Pick start", "pick 1"]


def test_status_lists_behaviors_checkpoints_scene_and_the_robot_pose() -> None:
    runner = Runner(ai2r_tree())
    runner.context.scene.put(
        "Door",
        object_type="DOOR_PANEL",
        parent_frame_name="MidFeetZUp",
        pose=POSE.default(x=2.0),
        is_established=True,
    )
    runner.context.scene.put("Ghost", parent_frame_name="NoSuchFrame")
    runner.tick()
    status = runner.status()
    assert status.node_name == "reasoning"
    assert status.available_behaviors == ["Pick", "Place", "Inspect"]
    assert status.checkpoints == ["Pick start", "Place start", "Release", "Inspect start"]
    assert status.object_names == ["Door", "Ghost"]
    assert status.object_types[0] == "DOOR_PANEL" and status.object_established == [True, False]
    assert status.object_parent_frames == ["MidFeetZUp", "NoSuchFrame"]
    assert status.object_poses[0].position.x == pytest.approx(2.0)
    # mid-feet at (1, 2) facing +y: 2 m ahead of it is (1, 4)
    assert status.object_in_world_known == [True, False]
    door = status.object_poses_in_world[0].position
    assert (door.x, door.y, door.z) == pytest.approx((1.0, 4.0, 0.0))
    assert status.robot_pose_known
    assert status.robot_mid_feet_in_world.position.y == pytest.approx(2.0)


def test_status_goes_out_at_ten_hertz_and_at_once_after_a_command() -> None:
    runner = Runner(ai2r_tree())
    runner.context.now_s = 0.0
    for _ in range(10):
        runner.context.ai2r_commands = []
        runner.executor.tick(runner.context)
        runner.context.now_s += 0.025
    assert len(runner.context.outbox) == 3  # t = 0, 0.1, 0.2
    runner.context.outbox.clear()
    runner.context.ai2r_commands = [command("Nowhere")]
    runner.executor.tick(runner.context)
    assert len(runner.context.outbox) == 1


def test_status_reports_failures_with_their_messages() -> None:
    runner = Runner(ai2r_tree())
    runner.send(command("Inspect"))
    runner.run()
    runner.tick()
    status = runner.status()
    assert status.failed_nodes == ["look"]
    assert status.failure_messages == [
        "'Cup' not perceived after 0.2 s: no established 'Cup' in the behavior scene; "
        "no DETECTIONS have arrived from perception (is bin/perception running?)"
    ]
    assert runner.control.automatic_execution is False


def test_failures_are_kept_up_to_the_limit_newest_last() -> None:
    runner = Runner(ai2r_tree())
    runner.send(command("Inspect", repeat=MAX_FAILURES + 3))
    runner.run(limit=500)
    status = runner.status()
    assert status.num_failures == MAX_FAILURES
    assert status.failed_nodes == ["look"] * MAX_FAILURES
    assert list(status.failure_times_s) == sorted(status.failure_times_s)
    assert runner.started().count("look") == MAX_FAILURES + 3


def test_repeats_cycle_through_the_targets_in_order() -> None:
    runner = Runner(ai2r_tree())
    runner.send(command("Pick", "Place", repeat=3))
    runner.run()
    runs = [name for name in runner.started() if name.endswith(" start")]
    assert runs == ["Pick start", "Place start", "Pick start"]
    assert runner.status().repeats_remaining == 0 and runner.control.automatic_execution is False


def _random_runs(seed: int) -> list[str]:
    runner = Runner(ai2r_tree(randomize_gotos=True, random_seed=seed))
    runner.send(command("Pick", "Place", "Inspect", repeat=12, request_id=3))
    runner.run(limit=1000)
    return [name for name in runner.started() if name.endswith(" start")]


def test_randomized_repeats_are_reproducible_with_a_seed() -> None:
    first = _random_runs(seed=11)
    assert len(first) == 12
    assert first == _random_runs(seed=11)
    assert len(set(first)) > 1  # really drawn, not one target repeated
    assert first != _random_runs(seed=12)


def test_an_operator_stop_cancels_the_remaining_repeats() -> None:
    runner = Runner(ai2r_tree())
    runner.send(command("Pick", repeat=5))
    runner.tick()
    runner.control.automatic_execution = False
    runner.run()
    runner.tick(5)
    assert runner.started().count("Pick start") == 1
    assert runner.status().repeats_remaining == 0
    assert "repeats cancelled" in runner.ai2r.state.recent_log_messages[-1]["message"]


def test_a_failure_in_a_repeat_goes_on_with_the_next_one() -> None:
    runner = Runner(ai2r_tree())
    runner.send(command("Inspect", "Pick", repeat=3))
    runner.run()
    runs = [name for name in runner.started() if name.endswith(" start")]
    assert runs == ["Inspect start", "Pick start", "Inspect start"]
    assert runner.status().failed_nodes == ["look", "look"]
