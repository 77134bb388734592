"""Door traversal: the branch for the perceived door runs, entered at the door's state."""

from __future__ import annotations

import pytest

from behaviors.fields.modification_stamper import ModificationStamper
from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.registry.node_registry import by_json_type
from behaviors.sync.scene_replica import SceneReplica
from behaviors.sync.tree_replica import TreeReplica
from behaviors.tree.behavior_tree import BehaviorTree
from behaviors.tree.execution_control import ExecutionControl
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.root_executor import RootExecutor

BRANCHES = (
    "door/LeftPushDoor.json",
    "door/LeftPullDoor.json",
    "door/RightPushDoor.json",
    "door/RightPullDoor.json",
)


def node(kind: str, name: str, *children: NodeDefinition, **fields: object) -> NodeDefinition:
    definition = by_json_type(kind + "Definition").definition_class(name=name, **fields)
    definition.children.extend(children)
    return definition


def branch(name: str) -> NodeDefinition:
    tag = name.split("/")[1].removesuffix("Door.json")
    return node(
        "ActionSequence",
        name,
        node("CheckpointNode", "Closed"),
        node("WaitAction", f"unlatch {tag}", wait_duration=0.1),
        node("CheckpointNode", "Ajar"),
        node("WaitAction", f"open {tag}", wait_duration=0.1),
        node("CheckpointNode", "Open"),
        node("WaitAction", f"through {tag}", wait_duration=0.1),
    )


def run(
    door_type: str | None, angle_deg: float = 0.0, *, seen_when_approached: bool = False
) -> tuple[list[str], RootExecutor]:
    root = node(
        "DoorTraversal",
        "door/DoorTraversal.json",
        node("WaitAction", "approach", wait_duration=0.1),
        *(branch(name) for name in BRANCHES),
        node("CheckpointNode", "Through the door"),
    )
    tree = BehaviorTree(root, ReplicaRole.ROBOT)
    control = ExecutionControl(ModificationStamper(writer_id=1), ReplicaRole.ROBOT)
    control.automatic_execution = True
    scene = SceneReplica(TreeReplica(ReplicaRole.ROBOT))

    def perceive() -> None:
        scene.put(
            "DoorFrame",
            object_type="DOOR_FRAME",
            is_established=True,
            door_type=door_type,
            open_angle_in_degrees=angle_deg,
        )

    if door_type is not None and not seen_when_approached:
        perceive()
    context = ExecutionContext(scene=scene)
    executor = RootExecutor(tree, control)
    if seen_when_approached:
        # as a scene action that sets up the door frame does: the door appears in the scene
        # while the leaf finishes, after this tick's node updates
        approach = executor.executors[executor.leaves[0].id]
        finish = approach.update_while_executing

        def finish_and_perceive(context: ExecutionContext) -> ActionOutcome:
            outcome = finish(context)
            if outcome is ActionOutcome.SUCCEEDED:
                perceive()
            return outcome

        approach.update_while_executing = finish_and_perceive  # type: ignore[method-assign]
    for _ in range(100):
        executor.tick(context)
        context.now_s += 0.1
        if executor.finished or not control.automatic_execution:
            break
    return [leaf.name for event, leaf in executor.events if event == "started"], executor


def test_a_closed_right_pull_door_runs_only_its_branch_from_the_start() -> None:
    started, executor = run("RIGHT_PULL")
    assert started == [
        "approach",
        "Closed",
        "unlatch RightPull",
        "Ajar",
        "open RightPull",
        "Open",
        "through RightPull",
        "Through the door",
    ]
    traversal = executor.tree.root
    assert traversal.chosen_branch == "door/RightPullDoor.json"
    assert traversal.door_opening_state == "CLOSED"


def test_a_door_perceived_as_the_leaf_before_the_branches_ends_starts_its_own_branch() -> None:
    started, executor = run("RIGHT_PUSH", seen_when_approached=True)
    assert started == [
        "approach",
        "Closed",
        "unlatch RightPush",
        "Ajar",
        "open RightPush",
        "Open",
        "through RightPush",
        "Through the door",
    ]
    assert not any(event == "failed" for event, _ in executor.events)


@pytest.mark.parametrize("angle_deg, first", [(20.0, "Ajar"), (80.0, "Open")])
def test_an_ajar_or_open_door_enters_the_branch_at_its_checkpoint(
    angle_deg: float, first: str
) -> None:
    started, _ = run("LEFT_PUSH", angle_deg)
    assert started[:2] == ["approach", first]
    assert all("RightPull" not in name and "LeftPull" not in name for name in started)


def test_without_a_door_type_the_first_branch_leaf_fails_saying_why() -> None:
    started, executor = run(None)
    assert started == ["approach"]
    assert executor.control.automatic_execution is False
    failed = executor.leaves[executor.next_index]
    assert failed.has_failed
    assert "the door type is not known" in failed.recent_log_messages[-1]["message"]
    # reported as a failure, as the event logs of bin/behavior and the door scenario show it
    assert executor.events[-1] == ("failed", failed)


def test_what_the_traversal_perceived_and_chose_goes_into_its_log_once() -> None:
    _, executor = run("LEFT_PULL", 20.0)
    messages = [entry["message"] for entry in executor.tree.root.recent_log_messages]
    assert messages[0] == (
        "perceived 'DoorFrame': LEFT hinge, PULL, ajar; taking branch 'door/LeftPullDoor.json'"
    )
    # the reading stayed the same for the whole run: said once, not every tick
    assert len(messages) == 1


def test_a_door_type_no_branch_is_for_is_said() -> None:
    root = node(
        "DoorTraversal",
        "door/DoorTraversal.json",
        node("WaitAction", "approach", wait_duration=0.1),
        branch("door/LeftPushDoor.json"),
    )
    tree = BehaviorTree(root, ReplicaRole.ROBOT)
    control = ExecutionControl(ModificationStamper(writer_id=1), ReplicaRole.ROBOT)
    scene = SceneReplica(TreeReplica(ReplicaRole.ROBOT))
    scene.put("DoorFrame", object_type="DOOR_FRAME", is_established=True, door_type="RIGHT_PULL")
    executor = RootExecutor(tree, control)
    executor.tick(ExecutionContext(scene=scene))
    last = tree.root.recent_log_messages[-1]["message"]
    assert last == (
        "perceived 'DoorFrame': RIGHT hinge, PULL, closed; no branch of the traversal is for it"
    )
