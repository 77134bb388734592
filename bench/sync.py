"""Replication cost per tick: bytes and CPU, idle and with edits, against a full snapshot.

For trees of 50, 500 and 2000 nodes, an operator replica publishes every tick and the robot
replica decodes and merges what it sends. Measured per tick: the message size, and the CPU time
of publishing + encoding on the sender plus decoding + merging + topology on the receiver. The
baseline, measured in the same run on the same trees, sends every node in full every tick.
"""

from __future__ import annotations

import argparse
import json
import random
import time

from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.registry.node_registry import NODE_TYPES
from behaviors.sync import tree_message_codec as codec
from behaviors.sync.tree_replica import TreeReplica

SIZES = (50, 500, 2000)
FRACTIONS = (0.0, 0.01)
TICKS = 60


def random_tree(nodes: int, seed: int) -> NodeDefinition:
    """A tree of ``nodes`` nodes of every type: control nodes group, leaves hang below."""
    rng = random.Random(seed)
    control = [row for row in NODE_TYPES if not row.is_leaf]
    leaves = [row for row in NODE_TYPES if row.is_leaf]
    root = control[0].definition_class(name="bench")
    groups = [root]
    for index in range(nodes - 1):
        row = rng.choice(control if rng.random() < 0.15 else leaves)
        node = row.definition_class(name=f"node {index}")
        rng.choice(groups).children.append(node)
        if not row.is_leaf:
            groups.append(node)
    return root


def measure(nodes: int, fraction: float, everything: bool) -> dict[str, float]:
    """One row: average bytes and CPU per tick over TICKS ticks after the first exchange."""
    robot = TreeReplica(ReplicaRole.ROBOT)
    robot.replace_root(random_tree(nodes, seed=nodes))
    operator = TreeReplica(ReplicaRole.OPERATOR)
    for tick in range(3):  # join: the operator gets the whole tree, then they agree
        for sender, receiver in ((robot, operator), (operator, robot)):
            receiver.receive(codec.decode(codec.encode(sender.publish(tick))))
            receiver.apply_received(tick / 30)
    assert operator.tree is not None and len(operator.tree) == nodes
    rng = random.Random(1)
    ids = [state.id for state in operator.tree]
    owed = 0.0
    total_bytes, total_cpu_s = 0, 0.0
    for tick in range(3, 3 + TICKS):
        owed += fraction * nodes
        for _ in range(int(owed)):
            definition = operator.node(rng.choice(ids)).definition
            definition.notes = f"edit {tick} {rng.random():.6f}"
        owed -= int(owed)
        start = time.process_time()
        data = codec.encode(operator.publish(tick, everything=everything))
        robot.receive(codec.decode(data))
        robot.apply_received(tick / 30)
        total_cpu_s += time.process_time() - start
        total_bytes += len(data)
        operator.receive(codec.decode(codec.encode(robot.publish(tick))))  # keep both in step
        operator.apply_received(tick / 30)
    return {"bytes_per_tick": total_bytes / TICKS, "cpu_ms_per_tick": 1000 * total_cpu_s / TICKS}


def main() -> None:
    parser = argparse.ArgumentParser(prog="bench sync", description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="one JSON object per row")
    args = parser.parse_args()
    if not args.json:
        print(
            f"{'nodes':>6} {'edited':>7} {'bytes/tick':>11} {'full bytes':>11} {'ratio':>6} "
            f"{'cpu ms':>7} {'full cpu ms':>11} {'ratio':>6}"
        )
    for nodes in SIZES:
        for fraction in FRACTIONS:
            delta = measure(nodes, fraction, everything=False)
            full = measure(nodes, fraction, everything=True)
            row = {
                "nodes": nodes,
                "edited_fraction": fraction,
                "bytes_per_tick": round(delta["bytes_per_tick"]),
                "cpu_ms_per_tick": round(delta["cpu_ms_per_tick"], 3),
                "full_snapshot_bytes_per_tick": round(full["bytes_per_tick"]),
                "full_snapshot_cpu_ms_per_tick": round(full["cpu_ms_per_tick"], 3),
            }
            if args.json:
                print(json.dumps(row))
                continue
            print(
                f"{nodes:>6} {fraction:>7.0%} {row['bytes_per_tick']:>11} "
                f"{row['full_snapshot_bytes_per_tick']:>11} "
                f"{row['bytes_per_tick'] / row['full_snapshot_bytes_per_tick']:>6.2f} "
                f"{row['cpu_ms_per_tick']:>7.2f} {row['full_snapshot_cpu_ms_per_tick']:>11.2f} "
                f"{row['cpu_ms_per_tick'] / row['full_snapshot_cpu_ms_per_tick']:>6.2f}"
            )


if __name__ == "__main__":
    main()
