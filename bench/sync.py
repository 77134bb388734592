"""Replication cost per tick: bytes and CPU, idle and with edits, against a full snapshot.

For trees of 50, 500, 2000 and 10 000 nodes, one replica publishes every tick and the others decode
and merge what it sends: operators to the robot, and the robot to an operator (the robot's
publications carry the rolling keyframe, so its idle rate is the keyframe's cost); one more row
has ten operators at 2000 nodes. Measured per tick over one keyframe period: the message size,
and the CPU time of publishing + encoding on the senders plus decoding + merging + topology on
the receivers. The baseline, measured in the same run on the same trees, sends every node in full
every tick (over fewer ticks on the big trees). The fitted exponent says how the idle cost grows
with the tree.
"""

from __future__ import annotations

import argparse
import json
import random
import time

from figures import Figure, fitted_exponent, print_table

from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.registry.node_registry import NODE_TYPES
from behaviors.sync import tree_message_codec as codec
from behaviors.sync.tree_replica import KEYFRAME_TICKS, TreeReplica

SIZES = (50, 500, 2000, 10_000)
FRACTIONS = (0.0, 0.01)
SENDERS = (ReplicaRole.OPERATOR, ReplicaRole.ROBOT)
TICKS = KEYFRAME_TICKS
# full snapshots of big trees take long: about this many nodes' worth of ticks
FULL_SNAPSHOT_NODE_TICKS = 30_000
MANY_OPERATORS = 10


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


def measure(
    nodes: int,
    fraction: float,
    everything: bool,
    sender_role: ReplicaRole = ReplicaRole.OPERATOR,
    operators: int = 1,
    ticks: int = TICKS,
) -> dict[str, float]:
    """One row: average bytes and CPU per tick over ``ticks`` ticks after the first exchange.

    With operators sending, every operator edits ``fraction`` of the nodes per tick and bytes
    are per operator message; with the robot sending, the robot edits and every operator
    receives.
    """
    robot = TreeReplica(ReplicaRole.ROBOT)
    robot.replace_root(random_tree(nodes, seed=nodes))
    peers = [TreeReplica(ReplicaRole.OPERATOR) for _ in range(operators)]
    for tick in range(3):  # join: each operator gets the whole tree, then they agree
        for operator in peers:
            for sender, receiver in ((robot, operator), (operator, robot)):
                receiver.receive(codec.decode(codec.encode(sender.publish(tick))))
                receiver.apply_received(tick / 30)
    for operator in peers:
        assert operator.tree is not None and len(operator.tree) == nodes
    senders, receivers = ([robot], peers) if sender_role is ReplicaRole.ROBOT else (peers, [robot])
    rng = random.Random(1)
    ids = [state.id for state in robot.tree or ()]
    owed = 0.0
    total_bytes, total_cpu_s = 0, 0.0
    for tick in range(3, 3 + ticks):
        owed += fraction * nodes
        for sender in senders:
            for _ in range(int(owed)):
                definition = sender.node(rng.choice(ids)).definition
                definition.notes = f"edit {tick} {rng.random():.6f}"
        owed -= int(owed)
        start = time.process_time()
        for sender in senders:
            data = codec.encode(sender.publish(tick, everything=everything))
            message = codec.decode(data)
            for receiver in receivers:
                receiver.receive(message)
            total_bytes += len(data)
        for receiver in receivers:
            receiver.apply_received(tick / 30)
        total_cpu_s += time.process_time() - start
        for receiver in receivers:  # keep everyone in step
            reply = codec.decode(codec.encode(receiver.publish(tick)))
            for sender in senders:
                sender.receive(reply)
        for sender in senders:
            sender.apply_received(tick / 30)
    return {
        "bytes_per_tick": total_bytes / (ticks * len(senders)),
        "cpu_ms_per_tick": 1000 * total_cpu_s / ticks,
    }


def row_of(
    nodes: int, fraction: float, sender_role: ReplicaRole, operators: int = 1
) -> dict[str, float | str]:
    """One row: the delta protocol and the full snapshot on the same tree and edits."""
    delta = measure(nodes, fraction, False, sender_role, operators)
    full_ticks = max(3, min(TICKS, FULL_SNAPSHOT_NODE_TICKS // nodes))
    full = measure(nodes, fraction, True, sender_role, operators, ticks=full_ticks)
    return {
        "sender": sender_role.name.lower(),
        "nodes": nodes,
        "operators": operators,
        "edited_fraction": fraction,
        "bytes_per_tick": round(delta["bytes_per_tick"]),
        "cpu_ms_per_tick": round(delta["cpu_ms_per_tick"], 3),
        "full_snapshot_bytes_per_tick": round(full["bytes_per_tick"]),
        "full_snapshot_cpu_ms_per_tick": round(full["cpu_ms_per_tick"], 3),
    }


def run() -> list[dict[str, float | str]]:
    """Every row: each sender, size and edit rate, then ten operators at 2000 nodes idle."""
    rows = [
        row_of(nodes, fraction, sender)
        for sender in SENDERS
        for nodes in SIZES
        for fraction in FRACTIONS
    ]
    return [*rows, row_of(2000, 0.0, ReplicaRole.OPERATOR, MANY_OPERATORS)]


def figures(rows: list[dict]) -> list[Figure]:
    """The issue's targets at 2000 nodes (operators sending): idle and 1% edited, against the
    full snapshot; the robot's idle keyframe traffic against its full snapshot."""
    result = []
    for row in rows:
        if row["nodes"] != 2000 or row["operators"] != 1:
            continue
        full_ms = row["full_snapshot_cpu_ms_per_tick"]
        baseline = f"full snapshot {full_ms:.3f} ms"
        if row["sender"] == "robot":
            if row["edited_fraction"] == 0.0:
                ratio = row["bytes_per_tick"] / row["full_snapshot_bytes_per_tick"]
                result.append(Figure("robot idle bytes with keyframe, 2000 nodes", ratio, "",
                                     0.05, ratio, 0.05, "full snapshot bytes"))
        elif row["edited_fraction"] == 0.0:
            result.append(Figure("sync CPU per tick, 2000 nodes idle", row["cpu_ms_per_tick"],
                                 "ms", 1.0, row["cpu_ms_per_tick"] / full_ms, 0.006, baseline))
        else:
            result.append(Figure("sync CPU per tick, 2000 nodes 1% edited",
                                 row["cpu_ms_per_tick"], "ms", 2.0,
                                 row["cpu_ms_per_tick"] / full_ms, None, baseline))
    idle = [
        row for row in rows
        if row["edited_fraction"] == 0.0 and row["operators"] == 1 and row["sender"] == "operator"
    ]
    result.append(Figure("sync idle CPU growth with nodes (fitted exponent)",
                         fitted_exponent([r["nodes"] for r in idle],
                                         [r["cpu_ms_per_tick"] for r in idle]), "", None))
    return result


def main() -> None:
    parser = argparse.ArgumentParser(prog="bench sync", description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="one JSON object per row")
    args = parser.parse_args()
    rows = run()
    if args.json:
        for row in rows:
            print(json.dumps(row))
        return
    print_rows(rows)
    print()
    print_table(figures(rows))


def print_rows(rows: list[dict]) -> None:
    """One line per row: bytes and CPU per tick against the full snapshot's."""
    print(f"{'sender':>8} {'nodes':>6} {'ops':>4} {'edited':>7} {'bytes/tick':>11} "
          f"{'full bytes':>11} {'ratio':>6} {'cpu ms':>7} {'full cpu ms':>11} {'ratio':>6}")
    for row in rows:
        print(f"{row['sender']:>8} {row['nodes']:>6} {row['operators']:>4} "
              f"{row['edited_fraction']:>7.0%} {row['bytes_per_tick']:>11} "
              f"{row['full_snapshot_bytes_per_tick']:>11} "
              f"{row['bytes_per_tick'] / row['full_snapshot_bytes_per_tick']:>6.3f} "
              f"{row['cpu_ms_per_tick']:>7.2f} {row['full_snapshot_cpu_ms_per_tick']:>11.2f} "
              f"{row['cpu_ms_per_tick'] / row['full_snapshot_cpu_ms_per_tick']:>6.3f}")


if __name__ == "__main__":
    main()
