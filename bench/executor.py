"""Root executor tick time for trees of 50 and 500 leaves, against a bare per-node loop.

Each tree is sequences of waits, checkpoints, conditions and a fallback, run automatically with
robot time advancing 1/30 s per tick. The baseline, measured in the same run on the same tree,
is the least any tick must do: visit every node and write one status field.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

from behaviors.fields.modification_stamper import ModificationStamper
from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.registry.node_registry import by_json_type
from behaviors.tree.behavior_tree import BehaviorTree
from behaviors.tree.execution_control import ExecutionControl
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.root_executor import RootExecutor

SIZES = (50, 500)
TICKS = 300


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
    }


def main() -> None:
    parser = argparse.ArgumentParser(prog="bench executor", description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="one JSON object per row")
    args = parser.parse_args()
    if not args.json:
        print(f"{'leaves':>6} {'median ms':>10} {'p99 ms':>8} {'bare loop ms':>13} {'ratio':>6}")
    for leaves in SIZES:
        row = measure(leaves)
        if args.json:
            print(json.dumps({"leaves": leaves, **{k: round(v, 4) for k, v in row.items()}}))
            continue
        print(
            f"{leaves:>6} {row['median_ms']:>10.3f} {row['p99_ms']:>8.3f} "
            f"{row['baseline_median_ms']:>13.3f} "
            f"{row['median_ms'] / row['baseline_median_ms']:>6.1f}"
        )


if __name__ == "__main__":
    main()
