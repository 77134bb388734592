"""Tick-by-tick tests of the execution model with real leaves (waits, conditions, gotos)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from behaviors.fields.modification_stamper import ModificationStamper
from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.registry.node_registry import by_json_type
from behaviors.tree.behavior_tree import BehaviorTree
from behaviors.tree.execution_control import ExecutionControl
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.root_executor import RootExecutor

TICK_S = 0.1


def node(kind: str, name: str, *children: NodeDefinition, **fields: object) -> NodeDefinition:
    definition = by_json_type(kind + "Definition").definition_class(name=name, **fields)
    definition.children.extend(children)
    return definition


def wait(name: str, seconds: float = 0.25, after: str = "Previous") -> NodeDefinition:
    return node("WaitAction", name, wait_duration=seconds, execute_after_action=after)


def condition(name: str, kind: str = "SUCCEED", **fields: object) -> NodeDefinition:
    return node("ConditionNode", name, condition_type=kind, **fields)


class Runner:
    """A tree, its execution fields and the root executor, ticked in robot time."""

    def __init__(
        self, root: NodeDefinition, automatic: bool = True, concurrency: bool = True
    ) -> None:
        self.stamper = ModificationStamper(writer_id=1)
        self.tree = BehaviorTree(root, ReplicaRole.ROBOT)
        self.control = ExecutionControl(self.stamper, ReplicaRole.ROBOT)
        self.control.automatic_execution = automatic
        self.control.concurrency_enabled = concurrency
        self.executor = RootExecutor(self.tree, self.control)
        self.context = ExecutionContext()
        self.history: list[set[str]] = []

    def tick(self, count: int = 1) -> set[str]:
        for _ in range(count):
            self.executor.tick(self.context)
            self.history.append(self.executing())
            self.context.now_s += TICK_S
        return self.executing()

    def executing(self) -> set[str]:
        return {leaf.name for leaf in self.executor.leaves if leaf.is_executing}

    def run(self, limit: int = 200) -> None:
        for _ in range(limit):
            if self.executor.finished or not self.control.automatic_execution:
                return
            self.tick()

    def started(self) -> list[str]:
        """Leaf names in the order they started."""
        return [leaf.name for event, leaf in self.executor.events if event == "started"]

    def leaf(self, name: str):  # noqa: ANN201
        return next(leaf for leaf in self.executor.leaves if leaf.name == name)


def test_leaves_run_one_after_another_in_depth_first_order() -> None:
    runner = Runner(
        node(
            "ActionSequence",
            "root",
            wait("a"),
            node("ActionSequence", "inner", wait("b"), wait("c")),
            wait("d"),
        )
    )
    assert runner.tick() == {"a"}
    runner.run()
    assert runner.started() == ["a", "b", "c", "d"]
    assert runner.executor.finished


def test_a_leaf_that_waits_for_the_beginning_starts_with_the_previous_group() -> None:
    runner = Runner(
        node("ActionSequence", "root", wait("a", 0.5), wait("b", 0.2, "Beginning"), wait("c"))
    )
    assert runner.tick() == {"a", "b"}
    assert runner.executor.next_index == 2 and runner.leaf("c").is_next_for_execution


def test_without_concurrency_everything_is_strictly_sequential() -> None:
    runner = Runner(
        node("ActionSequence", "root", wait("a"), wait("b", after="Beginning")), concurrency=False
    )
    assert runner.tick() == {"a"}
    runner.run()
    assert runner.started() == ["a", "b"]


def test_naming_an_earlier_leaf_waits_for_it_and_not_for_the_previous() -> None:
    runner = Runner(
        node("ActionSequence", "root", wait("a", 0.15), wait("b", 1.0), wait("c", 0.1, after="a"))
    )
    runner.tick()
    assert runner.executing() == {"a"}
    runner.tick(3)  # a done after 0.15 s: b starts, and c (which waits only for a) with it
    assert any(running == {"b", "c"} for running in runner.history)


def test_naming_the_enclosing_sequence_means_the_leaf_before_it() -> None:
    runner = Runner(
        node(
            "ActionSequence",
            "root",
            wait("a", 0.3),
            node(
                "ActionSequence",
                "group",
                wait("b", 0.1, after="group"),
                wait("c", 0.1, after="group"),
            ),
        )
    )
    runner.tick(5)
    assert runner.started() == ["a", "b", "c"]
    assert any(running == {"b", "c"} for running in runner.history)


def test_a_failure_stops_automatic_execution_on_the_failed_leaf() -> None:
    runner = Runner(
        node("ActionSequence", "root", wait("a", 0.1), condition("check", "FAIL"), wait("b"))
    )
    runner.run()
    assert runner.control.automatic_execution is False
    assert runner.executor.next_index == 1
    assert runner.leaf("check").has_failed
    assert "b" not in runner.started()


def test_failure_reset_clears_failures_and_a_fixed_leaf_can_be_retried() -> None:
    runner = Runner(node("ActionSequence", "root", condition("check", "FAIL"), wait("b")))
    runner.run()
    runner.leaf("check").definition.condition_type = "SUCCEED"
    runner.control.failure_reset.request()
    runner.control.automatic_execution = True
    runner.run()
    assert not runner.leaf("check").has_failed
    assert runner.started()[-1] == "b" and runner.executor.finished


def test_fallback_skips_the_catch_when_the_try_succeeds() -> None:
    runner = Runner(
        node(
            "ActionSequence",
            "root",
            node("FallbackNode", "fb", condition("try"), wait("catch")),
            wait("after"),
        )
    )
    runner.run()
    assert runner.started() == ["try", "after"]
    assert runner.tree.find("/fb").phase == "SUCCEEDED"


def test_fallback_jumps_to_catch_when_try_fails() -> None:
    runner = Runner(
        node(
            "ActionSequence",
            "root",
            node("FallbackNode", "fb", condition("try", "FAIL"), wait("catch")),
            wait("after"),
        )
    )
    runner.run()
    assert runner.started() == ["try", "catch", "after"]
    assert runner.control.automatic_execution is True and runner.executor.finished
    assert runner.tree.find("/fb").phase == "CATCHING"


def test_a_try_sequence_failing_after_its_first_leaf_still_jumps_to_catch() -> None:
    attempt = node("ActionSequence", "attempt", wait("first", 0.1), condition("second", "FAIL"))
    runner = Runner(
        node(
            "ActionSequence",
            "root",
            node("FallbackNode", "fb", attempt, wait("catch")),
            wait("after"),
        ),
        concurrency=False,
    )
    runner.run()
    assert runner.started() == ["first", "second", "catch", "after"]
    assert runner.tree.find("/fb").phase == "CATCHING"


def test_a_leaf_after_a_skipped_branch_waits_for_what_came_before_the_branches() -> None:
    root = node("ActionSequence", "root", wait("before", 0.3), wait("skipped"), wait("taken"))
    runner = Runner(root)
    runner.leaf("skipped").is_active = False
    runner.run()
    assert runner.started() == ["before", "taken"]
    assert not any(running == {"before", "taken"} for running in runner.history)


def test_nested_fallbacks_catch_at_the_innermost_level() -> None:
    inner = node("FallbackNode", "inner", condition("inner try", "FAIL"), wait("inner catch"))
    outer = node("FallbackNode", "outer", inner, wait("outer catch"))
    runner = Runner(node("ActionSequence", "root", outer, wait("after")))
    runner.run()
    assert runner.started() == ["inner try", "inner catch", "after"]


def test_a_failing_catch_stops_execution() -> None:
    runner = Runner(
        node(
            "ActionSequence",
            "root",
            node("FallbackNode", "fb", condition("try", "FAIL"), condition("catch", "FAIL")),
            wait("after"),
        )
    )
    runner.run()
    assert runner.control.automatic_execution is False
    assert runner.executor.next_index == 1


def test_goto_continues_at_a_leaf() -> None:
    runner = Runner(
        node(
            "ActionSequence",
            "root",
            node("GotoNode", "jump", node_to_goto="c"),
            wait("b"),
            wait("c"),
        )
    )
    runner.run()
    assert runner.started() == ["jump", "c"]


def test_goto_to_a_sequence_continues_at_its_first_leaf() -> None:
    runner = Runner(
        node(
            "ActionSequence",
            "root",
            node("GotoNode", "jump", node_to_goto="late"),
            wait("b"),
            node("ActionSequence", "late", wait("c"), wait("d")),
        )
    )
    runner.run()
    assert runner.started() == ["jump", "c", "d"]


def test_goto_to_a_missing_node_fails() -> None:
    runner = Runner(
        node("ActionSequence", "root", node("GotoNode", "jump", node_to_goto="nope"), wait("b"))
    )
    runner.tick()
    goto = runner.leaf("jump")
    assert goto.has_failed and runner.control.automatic_execution is False
    assert "no node named 'nope'" in goto.recent_log_messages[-1]["message"]


def test_a_counter_loop_runs_a_bounded_number_of_times() -> None:
    runner = Runner(
        node(
            "ActionSequence",
            "root",
            node("CheckpointNode", "top"),
            wait("work", 0.1),
            node(
                "FallbackNode",
                "again",
                condition("more", "COUNTER", counter_limit=2),
                node("GotoNode", "stop", node_to_goto="done"),
            ),
            node("GotoNode", "loop", node_to_goto="top"),
            node("CheckpointNode", "done"),
        )
    )
    runner.run()
    assert [name for name in runner.started() if name == "work"] == ["work"] * 3
    assert runner.executor.finished and runner.control.automatic_execution
    # the failed count says why in the node log, for the operator who takes over
    assert "counted 3 of its limit 2" in runner.leaf("more").recent_log_messages[-1]["message"]


def test_manual_steps_start_one_leaf_each() -> None:
    runner = Runner(
        node("ActionSequence", "root", wait("a", 0.1), wait("b", 0.1, "Beginning")), automatic=False
    )
    assert runner.tick(3) == set()
    runner.control.manual_step.request()
    assert runner.tick() == {"a"}
    runner.tick(3)
    runner.control.manual_step.request()
    assert runner.tick() == {"b"}


def test_preview_mode_completes_every_leaf_without_waiting() -> None:
    runner = Runner(node("ActionSequence", "root", wait("a", 5.0), wait("b", 5.0)))
    runner.context.preview = True
    runner.tick()
    assert runner.executor.finished


def test_an_operator_moving_the_index_mid_run_redirects_execution() -> None:
    runner = Runner(node("ActionSequence", "root", wait("a", 0.3), wait("b"), wait("c")))
    runner.tick()
    runner.control.next_execution_index = 2  # an operator's edit: skip b
    runner.run()
    assert runner.started() == ["a", "c"]


def test_inserting_before_the_next_leaf_keeps_the_same_leaf_next() -> None:
    runner = Runner(node("ActionSequence", "root", wait("a", 0.3), wait("b"), wait("c")))
    runner.tick()
    assert runner.executor.next_index == 1
    runner.tree.insert(wait("new"), runner.tree.root, 0)
    runner.tick()
    assert runner.executor.leaves[runner.executor.next_index].name == "b"


def test_deleting_the_next_leaf_makes_its_successor_next() -> None:
    runner = Runner(node("ActionSequence", "root", wait("a", 0.3), wait("b"), wait("c")))
    runner.tick()
    runner.tree.remove(runner.tree.find("/b"))
    runner.run()
    assert runner.started() == ["a", "c"]


def test_a_replay_without_a_file_fails_that_node_only() -> None:
    runner = Runner(node("ActionSequence", "root", node("MimicAction", "mimic"), wait("b")))
    runner.tick()
    mimic = runner.leaf("mimic")
    assert mimic.has_failed and runner.control.automatic_execution is False
    assert "REPLAY needs a trajectoryFile" in mimic.recent_log_messages[-1]["message"]
    assert runner.executor.next_index == 0


def test_an_unknown_frame_fails_the_condition_with_the_name_in_its_log() -> None:
    runner = Runner(
        node(
            "ActionSequence",
            "root",
            condition("near", "PROXIMITY", frame_name_a="Chest", frame_name_b="door_panel"),
        )
    )
    runner.tick()
    message = runner.leaf("near").recent_log_messages[-1]["message"]
    assert "unknown frame 'Chest'" in message
    assert runner.leaf("near").has_failed


def test_a_frame_outside_the_box_fails_the_containment_saying_where_it_was() -> None:
    box = {"shape_type": "BOX", "shape_dimensions": [0.1, 0.1, 0.34]}
    runner = Runner(
        node(
            "ActionSequence",
            "root",
            condition("held", "CONTAINMENT", frame_name_a="lever", frame_name_b="palm", **box),
            condition("far", "CONTAINMENT", frame_name_a="handle", frame_name_b="palm", **box),
        )
    )
    frames = runner.context.frames
    frames.add("palm", "World", pin.SE3(np.eye(3), np.array([1.0, 0.0, 1.0])))
    frames.add("lever", "World", pin.SE3(np.eye(3), np.array([1.02, 0.0, 1.15])))
    frames.add("handle", "World", pin.SE3(np.eye(3), np.array([1.08, 0.0, 1.0])))
    runner.run()
    assert runner.leaf("held").last_result == "SUCCESS" and not runner.leaf("held").has_failed
    assert runner.leaf("far").has_failed
    message = runner.leaf("far").recent_log_messages[-1]["message"]
    assert "'handle' at (0.080, 0.000, 0.000) m in 'palm'" in message and "box" in message


def test_a_waiting_leaf_times_out_only_past_its_limit() -> None:
    runner = Runner(node("ActionSequence", "root", wait("long", 2.0)))
    runner.run()
    assert runner.executor.finished and not runner.leaf("long").has_failed


def test_a_failing_inner_catch_is_caught_by_the_outer_fallback() -> None:
    inner = node(
        "FallbackNode", "inner", condition("inner try", "FAIL"), condition("inner catch", "FAIL")
    )
    outer = node("FallbackNode", "outer", inner, wait("outer catch"))
    runner = Runner(node("ActionSequence", "root", outer, wait("after")))
    runner.run()
    assert runner.started() == ["inner try", "inner catch", "outer catch", "after"]


def test_leaves_under_an_inactive_node_are_skipped() -> None:
    runner = Runner(
        node(
            "ActionSequence",
            "root",
            wait("a", 0.1),
            node("ActionSequence", "branch", wait("b"), wait("c")),
            wait("d", 0.1),
        )
    )
    runner.tree.find("/branch").is_active = False
    runner.run()
    assert runner.started() == ["a", "d"] and runner.executor.finished


def _log(state) -> list[str]:  # noqa: ANN001
    return [entry["message"] for entry in state.recent_log_messages]


def test_deleting_a_running_leaf_stops_it_and_its_parent_says_why() -> None:
    runner = Runner(node("ActionSequence", "root", node("ActionSequence", "inner", wait("a", 5.0))))
    runner.tick(2)
    leaf = runner.leaf("a")
    inner = leaf.parent
    assert leaf.is_executing
    runner.tree.remove(leaf)
    runner.tick()
    assert runner.executing() == set()
    assert ("stopped", leaf) in runner.executor.events
    assert _log(leaf)[-1] == "stopped: deleted from the tree"
    assert _log(inner)[-1] == "stopped 'a': deleted from the tree"
    assert not leaf.has_failed


def test_deleting_the_parent_of_a_running_leaf_logs_on_the_nearest_remaining_node() -> None:
    runner = Runner(node("ActionSequence", "root", node("ActionSequence", "inner", wait("a", 5.0))))
    runner.tick(2)
    inner = runner.leaf("a").parent
    runner.tree.remove(inner)
    runner.tick()
    assert runner.executing() == set()
    assert _log(runner.tree.root)[-1] == "stopped 'a': deleted from the tree"


def test_a_goto_stops_the_leaves_running_beside_it() -> None:
    runner = Runner(
        node(
            "ActionSequence",
            "root",
            wait("long", 5.0),
            node("GotoNode", "jump", node_to_goto="end", execute_after_action="Beginning"),
            wait("skipped"),
            wait("end"),
        )
    )
    runner.tick()
    assert _log(runner.leaf("long"))[-1] == "stopped: skipped: 'jump' went to 'end'"
    assert "long" not in runner.executing()
    runner.run()
    assert runner.started() == ["long", "jump", "end"]


def test_an_ai2r_goto_request_stops_the_running_leaves() -> None:
    runner = Runner(node("ActionSequence", "root", wait("a", 5.0), wait("b")))
    runner.tick()
    target = runner.leaf("b")
    root = runner.executor.executors[runner.tree.root.id]
    # the root asks, as an AI2R node's update does
    root.update = lambda context: setattr(context, "goto_request", target)  # type: ignore[method-assign]
    runner.tick()
    assert _log(runner.leaf("a"))[-1] == "stopped: skipped: a request went to 'b'"
    assert runner.executing() == {"b"}


def test_an_operator_stop_stops_every_executing_leaf_and_pauses_on_the_first() -> None:
    runner = Runner(
        node(
            "ActionSequence",
            "root",
            wait("a", 5.0),
            node("ActionSequence", "inner", wait("b", 5.0, "Beginning")),
            wait("c"),
        )
    )
    assert runner.tick(2) == {"a", "b"}
    a, b = runner.leaf("a"), runner.leaf("b")
    runner.control.stop.request()
    runner.tick(3)
    assert runner.executing() == set()
    assert ("stopped", a) in runner.executor.events and ("stopped", b) in runner.executor.events
    assert runner.control.automatic_execution is False
    assert runner.executor.next_index == 0 and a.is_next_for_execution
    assert _log(a)[-1] == _log(b)[-1] == "stopped: by the operator"
    assert _log(b.parent)[-1] == "stopped 'b': by the operator"
    assert _log(runner.tree.root)[-2:] == [
        "stopped 'a': by the operator",
        "the operator stopped execution: stopped 'a', 'b'; next is 'a'",
    ]
    assert not a.has_failed and not b.has_failed
    runner.control.automatic_execution = True  # resuming runs the stopped leaves again
    runner.run()
    assert runner.started() == ["a", "b", "a", "b", "c"] and runner.executor.finished


def test_an_operator_stop_with_nothing_executing_pauses_and_says_so() -> None:
    runner = Runner(node("ActionSequence", "root", wait("a")), automatic=False)
    runner.tick()
    before = runner.control.modified("automaticExecution")
    runner.control.stop.request()
    runner.tick()
    # written again although it was off, so every replica sees the stop was taken
    assert runner.control.modified("automaticExecution") > before
    assert runner.control.automatic_execution is False
    assert _log(runner.tree.root)[-1] == "the operator stopped execution: nothing was executing"
    runner.tick(3)
    assert runner.started() == []


def test_an_operator_stop_cancels_what_a_leaf_commanded() -> None:
    runner = Runner(node("ActionSequence", "root", wait("a", 5.0)))
    runner.tick()
    cancelled: list[float] = []
    executor = runner.executor.executors[runner.leaf("a").id]
    executor.cancel = lambda context: cancelled.append(context.now_s)  # type: ignore[method-assign]
    runner.control.stop.request()
    runner.tick()
    assert len(cancelled) == 1 and runner.executing() == set()


def test_editing_what_a_leaf_waits_for_between_ticks_regroups_the_leaves() -> None:
    runner = Runner(node("ActionSequence", "root", wait("a", 1.0), wait("b", 0.2), wait("c")))
    assert runner.tick() == {"a"}
    runner.leaf("b").definition.execute_after_action = "Beginning"
    assert runner.tick() == {"a", "b"}
    assert runner.leaf("c").is_next_for_execution and not runner.leaf("b").is_next_for_execution


def test_an_update_given_to_a_node_after_it_ran_is_called_every_tick() -> None:
    runner = Runner(node("ActionSequence", "root", wait("a", 1.0)))
    runner.tick()
    group = runner.executor.executors[runner.tree.root.id]
    updates: list[float] = []
    group.update = lambda context: updates.append(context.now_s)  # type: ignore[method-assign]
    runner.tick(3)
    assert len(updates) == 3
