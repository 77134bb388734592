"""The randomized replication battery: replicas converge and keep every edit, and the battery
catches a broken merge or a network that never heals.

Each seed runs ``ReplicationSchedule`` (``behaviors/sync/battery/``), which ``bin/bench battery``
runs by the thousand. Replay one seed: ``BATTERY_SEED=7 .venv/bin/python -m pytest
tests/behaviors/sync/battery/test_replication_schedule.py -q -p no:cacheprovider`` (add
``-m slow`` for the heavier variant), or ``bin/bench battery --schedules 1 --first-seed 7
--ticks 150 --trace`` to print every action.
"""

from __future__ import annotations

import os
import random

import pytest

from behaviors.fields.bidirectional_field import BidirectionalField
from behaviors.fields.last_modified import LastModified
from behaviors.fields.replica_role import ReplicaRole
from behaviors.registry.node_registry import NODE_TYPES
from behaviors.sync import tree_message_codec as codec
from behaviors.sync.battery import (
    BatterySettings,
    Publication,
    ReplicationSchedule,
    ScheduleResult,
    SimulatedNetwork,
    random_value,
)
from behaviors.sync.sync_tick import SyncTick
from behaviors.sync.tree_replica import TreeReplica
from behaviors.sync.tree_snapshot import TreeSnapshot
from behaviors.tree.execution_control import ExecutionControl

_env_seed = os.environ.get("BATTERY_SEED")
FAST_SEEDS = [int(_env_seed)] if _env_seed else list(range(20))
QUICK_SEEDS = 4
"""The first seeds run in ``bin/test --fast``; the rest are slow, so that it stays short."""
SLOW_SEEDS = [int(_env_seed)] if _env_seed else list(range(1000, 1016))
"""Heavy seeds run on ``door/DoorTraversal.json``, whose branches grow as they are authored (a
seed costs several seconds); the search at scale is ``bin/bench battery``, thousands of schedules."""
HEAVY = BatterySettings(
    ticks=400, quiet_ticks=90, max_delay=8, settle_ticks=10, tree="door/DoorTraversal.json"
)


def verdict(result: ScheduleResult) -> str:
    recent = "\n  ".join(result.recent_actions)
    return (
        f"seed {result.seed} (loss {result.loss:.2f}): "
        + "; ".join(result.problems)
        + f"\nrecent actions:\n  {recent}"
    )


def test_random_values_cover_every_field_of_every_node_type() -> None:
    rng = random.Random(0)
    for row in NODE_TYPES:
        for holder in (row.definition_class, row.state_class):
            for spec in holder.specs:
                for _ in range(5):
                    value = random_value(spec.value_type, rng)
                    assert spec.value_type.validate(value) == value
    for spec in ExecutionControl.specs:
        random_value(spec.value_type, rng)


@pytest.mark.parametrize(
    "seed",
    [
        pytest.param(seed, marks=[pytest.mark.slow] if index >= QUICK_SEEDS else [])
        for index, seed in enumerate(FAST_SEEDS)
    ],
)
def test_replicas_converge_and_keep_every_edit(seed: int) -> None:
    result = ReplicationSchedule(seed, BatterySettings()).run()

    assert result.ok, verdict(result)
    assert result.ticks_to_converge is not None and result.writes_checked > 0
    assert result.actions.get("field", 0) > 20
    assert result.sent > 500


@pytest.mark.slow
@pytest.mark.parametrize("seed", SLOW_SEEDS)
def test_replicas_converge_and_keep_every_edit_heavy(seed: int) -> None:
    # delays of up to 8 ticks per hop: a header set (30 ticks), a request and its payload
    # can take 30 + 3 * 8 ticks to heal a loss, so the quiet phase is longer than the fast one's
    result = ReplicationSchedule(seed, HEAVY).run()

    assert result.ok, verdict(result)


@pytest.mark.slow
def test_battery_exercises_every_kind_of_action() -> None:
    # the fast seeds together must have done everything the battery claims to cover
    counts: dict[str, int] = {}
    for seed in FAST_SEEDS[:8] if not _env_seed else FAST_SEEDS:
        result = ReplicationSchedule(seed, BatterySettings(ticks=120)).run()
        for kind, count in result.actions.items():
            counts[kind] = counts.get(kind, 0) + count
    expected = {
        "field",
        "execution",
        "insert",
        "subtree",
        "delete",
        "move",
        "reorder",
        "manual-step",
        "failure-reset",
        "status",
        "status-log",
        "restart",
        "join",
        "late-join",
    }
    if not _env_seed:
        expected.add("replace-root")
    assert expected <= set(counts), f"never done: {expected - set(counts)}; done: {counts}"


# ----------------------------------------------------------------------------- it can fail


def test_battery_catches_a_merge_that_keeps_the_older_write(monkeypatch) -> None:
    def keep_older(self: BidirectionalField, value: object, modified: LastModified) -> bool:
        if modified >= self.modified:  # the comparison turned round
            return False
        self.value, self.modified = value, modified
        return True

    monkeypatch.setattr(BidirectionalField, "merge", keep_older)
    results = [ReplicationSchedule(seed, BatterySettings(ticks=60)).run() for seed in range(3)]

    assert not any(result.ok for result in results)
    assert all(result.lost_edits > 0 for result in results)


def test_battery_catches_a_merge_that_drops_text_written_elsewhere(monkeypatch) -> None:
    merge = BidirectionalField.merge

    def drop_text(self: BidirectionalField, value: object, modified: LastModified) -> bool:
        return False if isinstance(value, str) else merge(self, value, modified)

    monkeypatch.setattr(BidirectionalField, "merge", drop_text)
    result = ReplicationSchedule(1, BatterySettings(ticks=60)).run()

    assert not result.converged and result.lost_edits > 0
    # which writes are lost depends on the tree's content (door/RightPullDoor.json): any text
    # field (name, notes, executeAfterAction); what must be named is that the lost values are text
    lost = [problem for problem in result.problems if problem.startswith("write lost")]
    assert lost and all(", value='" in p for p in lost)


def test_battery_catches_an_operator_cut_off_for_good(monkeypatch) -> None:
    settings = BatterySettings(ticks=60)
    due = SimulatedNetwork.due

    def cut_off(self: SimulatedNetwork, receiver: str, tick: int) -> list[Publication]:
        delivered = due(self, receiver, tick)
        return [] if receiver.startswith("op1#") and tick >= settings.ticks - 10 else delivered

    monkeypatch.setattr(SimulatedNetwork, "due", cut_off)
    result = ReplicationSchedule(0, settings).run()

    assert not result.converged and result.ticks_to_converge is None
    assert result.problems[0].startswith(f"not agreed after {settings.quiet_ticks} quiet ticks")


def test_sync_tick_publishes_once_and_advances_the_update_number() -> None:
    replica = TreeReplica(ReplicaRole.OPERATOR, 5)
    sent: list[TreeSnapshot] = []
    snapshot = SyncTick(replica, sent.append).tick(10.0, 10.0)
    assert sent == [snapshot] and isinstance(codec.encode(snapshot), bytes)
    assert replica.update_number == 1


@pytest.mark.parametrize("seed", [5547, 8293])
def test_a_root_replaced_just_before_its_author_restarts_does_not_leave_the_robot_treeless(
    seed: int,
) -> None:
    # found by bin/bench battery --schedules 10000: an operator replaced the root and restarted
    # before any peer had the new root's header; the robot took the new root id and had no tree
    result = ReplicationSchedule(seed, BatterySettings()).run()

    assert result.ok, verdict(result)
