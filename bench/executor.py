"""Root executor tick time for trees of 50, 500 and 5000 leaves, against a bare loop and py_trees.

Each tree is sequences of waits, checkpoints, conditions and a fallback, run automatically with
robot time advancing 1/30 s per tick, so a few leaves run at a time. Two baselines, measured in
the same run on trees of the same shape: the bare loop, the least a tick visiting every node
must do (visit every node and write one status field), and py_trees 2.6
(``BehaviourTree.tick()`` of memory sequences, a memory selector for each fallback, a
three-tick ``TickCounter`` for each wait and ``Success`` for the rest). The fitted exponent says
how the tick grows with the tree.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import py_trees
from figures import Figure, fitted_exponent, print_table

from behaviors.fields.modification_stamper import ModificationStamper
from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.registry.node_registry import by_json_type
from behaviors.tree.behavior_tree import BehaviorTree
from behaviors.tree.execution_control import ExecutionControl
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.root_executor import RootExecutor

SIZES = (50, 500, 5000)
TICKS = 300
WAIT_TICKS = 3  # a 0.1 s wait at 30 Hz


def make(kind: str, name: str, **fields: object) -> NodeDefinition:
    return by_json_type(kind + "Definition").definition_class(name=name, **fields)


def tree_of(leaves: int) -> NodeDefinition:
    """Groups of ten leaves; every fifth group is a fallback with a catch."""
    root = make("ActionSequence", "bench")
    for group in range(leaves // 10):
        kind = "FallbackNode" if group % 5 == 4 else "ActionSequence"
        parent = make(kind, f"group {group}")
        for index in range(10):
            name = f"leaf {group}.{index}"
            if index % 3 == 0:
                child = make("WaitAction", name, wait_duration=0.1)
            elif index % 3 == 1:
                child = make("CheckpointNode", name)
            else:
                child = make("ConditionNode", name, condition_type="SUCCEED")
            parent.children.append(child)
        root.children.append(parent)
    return root


def py_trees_of(leaves: int) -> py_trees.trees.BehaviourTree:
    """The same shape in py_trees: groups of ten leaves, every fifth group a fallback."""
    groups: list[py_trees.behaviour.Behaviour] = []
    for group in range(leaves // 10):
        children: list[py_trees.behaviour.Behaviour] = []
        for index in range(10):
            name = f"leaf {group}.{index}"
            if index % 3 == 0:
                children.append(py_trees.behaviours.TickCounter(
                    name, WAIT_TICKS, py_trees.common.Status.SUCCESS))
            else:
                children.append(py_trees.behaviours.Success(name))
        if group % 5 == 4:
            # the try is the first leaf; the catch, skipped when it succeeds, the rest
            try_group = py_trees.composites.Sequence("try", True, children[:1])
            catch = py_trees.composites.Sequence("catch", True, children[1:])
            groups.append(py_trees.composites.Selector(f"group {group}", True,
                                                       [try_group, catch]))
        else:
            groups.append(py_trees.composites.Sequence(f"group {group}", True, children))
    return py_trees.trees.BehaviourTree(py_trees.composites.Sequence("bench", True, groups))


def measure_py_trees(leaves: int) -> float:
    """The median tick of the py_trees tree [ms]; it starts over each time it succeeds."""
    tree = py_trees_of(leaves)
    tree.setup()
    ticks_s = []
    for _ in range(TICKS):
        start = time.perf_counter()
        tree.tick()
        ticks_s.append(time.perf_counter() - start)
    return 1000 * statistics.median(ticks_s)


def measure(leaves: int) -> dict[str, float]:
    tree = BehaviorTree(tree_of(leaves), ReplicaRole.ROBOT)
    control = ExecutionControl(ModificationStamper(writer_id=1), ReplicaRole.ROBOT)
    control.automatic_execution = True
    executor = RootExecutor(tree, control)
    context = ExecutionContext()
    ticks_s, bare_s = [], []
    for tick in range(TICKS):
        context.now_s = tick / 30
        if executor.finished:  # loop the tree so every tick has work
            control.next_execution_index = 0
        start = time.perf_counter()
        executor.tick(context)
        ticks_s.append(time.perf_counter() - start)
        executor.events.clear()
        start = time.perf_counter()
        for state in tree:
            if isinstance(state, ActionNodeState):
                state.can_execute = True
        bare_s.append(time.perf_counter() - start)
    return {
        "median_ms": 1000 * statistics.median(ticks_s),
        "p99_ms": 1000 * sorted(ticks_s)[int(0.99 * len(ticks_s))],
        "baseline_median_ms": 1000 * statistics.median(bare_s),
        "py_trees_median_ms": measure_py_trees(leaves),
    }


def figures(rows: dict[int, dict[str, float]]) -> list[Figure]:
    """The issue's targets: the 500-leaf tick against the bare loop, py_trees at every size."""
    row = rows[500]
    result = [
        Figure("executor tick median, 500 leaves", row["median_ms"], "ms", 0.3,
               row["median_ms"] / row["baseline_median_ms"], 0.7,
               f"bare loop over the tree {row['baseline_median_ms']:.3f} ms"),
    ]
    for leaves, size_row in rows.items():
        result.append(Figure(f"executor tick median, {leaves} leaves, vs py_trees",
                             size_row["median_ms"], "ms", None,
                             size_row["median_ms"] / size_row["py_trees_median_ms"], 1.0,
                             f"py_trees tick {size_row['py_trees_median_ms']:.3f} ms"))
    result.append(Figure("executor tick growth with leaves (fitted exponent)",
                         fitted_exponent(list(rows), [r["median_ms"] for r in rows.values()]),
                         "", None))
    return result


def run() -> dict[int, dict[str, float]]:
    """One row per tree size."""
    return {leaves: measure(leaves) for leaves in SIZES}


def main() -> None:
    parser = argparse.ArgumentParser(prog="bench executor", description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="one JSON object per row")
    args = parser.parse_args()
    rows = run()
    if args.json:
        for leaves, row in rows.items():
            print(json.dumps({"leaves": leaves, **{k: round(v, 4) for k, v in row.items()}}))
        return
    print_rows(rows)
    print()
    print_table(figures(rows))


def print_rows(rows: dict[int, dict[str, float]]) -> None:
    """One line per tree size: the tick, the bare loop and py_trees, with the ratios."""
    print(f"{'leaves':>6} {'median ms':>10} {'p99 ms':>8} {'bare loop ms':>13} {'ratio':>6} "
          f"{'py_trees ms':>12} {'ratio':>6}")
    for leaves, row in rows.items():
        print(f"{leaves:>6} {row['median_ms']:>10.3f} {row['p99_ms']:>8.3f} "
              f"{row['baseline_median_ms']:>13.3f} "
              f"{row['median_ms'] / row['baseline_median_ms']:>6.1f} "
              f"{row['py_trees_median_ms']:>12.3f} "
              f"{row['median_ms'] / row['py_trees_median_ms']:>6.1f}")


if __name__ == "__main__":
    main()
