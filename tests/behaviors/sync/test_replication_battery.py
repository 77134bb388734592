"""Randomized battery: one robot and three operators editing one tree over a lossy network.

Each seed runs a simulated network (per-link queues with loss, duplication, delay and
reordering; every message goes through ``tree_message_codec`` as bytes) and four replicas that
tick through ``SyncTick`` with random local work: field edits of every value type, execution
fields, inserts, subtree loads, deletes, moves, reorders, root replacement, one-shot requests, and
robot status. Operators join late and restart. Every replica's clock has an offset of hours and
a rate off by up to 50 %. After the edits stop and the network turns reliable, every replica must
hold the same tree, and no field write may be lost except to a newer write of that field.

Replay one seed: ``BATTERY_SEED=7 .venv/bin/python -m pytest
tests/behaviors/sync/test_replication_battery.py -q -p no:cacheprovider`` (add ``-m slow`` for
the heavier variant; ``BATTERY_TRACE=1`` prints every action).
"""

from __future__ import annotations

import os
import random
import string
from collections import deque
from dataclasses import dataclass, field
from typing import Any

import pytest

from behaviors.errors import BehaviorTreeError
from behaviors.fields.bidirectional_field import BidirectionalField
from behaviors.fields.last_modified import LastModified
from behaviors.fields.replica_role import ReplicaRole
from behaviors.io import BehaviorFileLoader
from behaviors.registry.node_registry import NODE_TYPES
from behaviors.sync import tree_message_codec as codec
from behaviors.sync.sync_message_error import SyncMessageError
from behaviors.sync.sync_tick import SyncTick
from behaviors.sync.tree_replica import TreeReplica
from behaviors.sync.tree_snapshot import TreeSnapshot
from behaviors.tree.execution_control import ExecutionControl
from behaviors.values.number_list import NumberList
from behaviors.values.record import Record, RecordList
from behaviors.values.scalar_types import Boolean, Choice, Integer, Number, Text
from behaviors.values.value_type import ValueType

TICK_S = 1.0 / 30.0
HOUR_S = 3600.0
EXECUTION = 0  # ledger key of the root's execution fields
SUBTREES = (
    "gestures/Wave.json",
    "gestures/Stretch.json",
    "look/LookAround.json",
    "table/ApproachTable.json",
    "walk/WalkSquare.json",
)
TEXT_ALPHABET = string.ascii_letters + string.digits + " _-/.é门→"

_env_seed = os.environ.get("BATTERY_SEED")
FAST_SEEDS = [int(_env_seed)] if _env_seed else list(range(20))
QUICK_SEEDS = 4
"""The first seeds run in ``bin/test --fast``; the rest are slow, so that it stays short."""
SLOW_SEEDS = [int(_env_seed)] if _env_seed else list(range(1000, 1030))
TRACE = bool(os.environ.get("BATTERY_TRACE"))


# ----------------------------------------------------------------------------- values


def random_value(value_type: ValueType, rng: random.Random) -> Any:
    """A valid random value of any field value type."""
    if isinstance(value_type, Choice):
        value: Any = rng.choice(value_type.options)
    elif isinstance(value_type, Text):
        value = "".join(rng.choice(TEXT_ALPHABET) for _ in range(rng.randint(0, 12)))
    elif isinstance(value_type, Boolean):
        value = rng.random() < 0.5
    elif isinstance(value_type, Integer):
        value = rng.randint(max(value_type.minimum, -1000), 1000)
    elif isinstance(value_type, Number):
        value = rng.choice([0.0, 1.0, rng.uniform(-100.0, 100.0), rng.uniform(-1e-3, 1e-3)])
        if value_type.minimum is not None:
            value = value_type.minimum + abs(value)
    elif isinstance(value_type, NumberList):
        size = value_type.length if value_type.length is not None else rng.randint(0, 5)
        value = [random_value(value_type.element, rng) for _ in range(size)]
    elif isinstance(value_type, Record):
        value = {spec.json_name: random_value(spec.value_type, rng) for spec in value_type.fields}
    elif isinstance(value_type, RecordList):
        value = [random_value(value_type.item, rng) for _ in range(rng.randint(0, 3))]
    else:
        raise AssertionError(f"no random values for {type(value_type).__name__}; add them here")
    return value_type.validate(value)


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


# ----------------------------------------------------------------------------- network


class Network:
    """Per-link queues with random loss, duplication, delay (0..max_delay ticks) and reordering.

    Messages are bytes; each delivery decodes them again, as each receiver would.
    """

    def __init__(self, rng: random.Random, max_delay: int) -> None:
        self.rng = rng
        self.max_delay = max_delay
        self.loss = 0.0
        self.duplication = 0.0
        self.echo = 0.1
        self.queues: dict[str, list[tuple[int, float, bytes]]] = {}
        self.sent = 0

    def attach(self, name: str) -> None:
        self.queues[name] = []

    def detach(self, name: str) -> None:
        self.queues.pop(name, None)

    def send(self, sender: str, data: bytes, tick: int) -> None:
        self.sent += 1
        rng = self.rng
        for receiver, queue in self.queues.items():
            if receiver == sender and rng.random() >= self.echo:
                continue  # multicast loops some publications back to their sender
            if rng.random() < self.loss:
                continue
            copies = 2 if rng.random() < self.duplication else 1
            for _ in range(copies):
                delay = rng.randint(0, self.max_delay)
                queue.append((tick + delay, rng.random(), data))

    def due(self, receiver: str, tick: int) -> list[bytes]:
        queue = self.queues.get(receiver, [])
        ready = sorted(entry for entry in queue if entry[0] <= tick)
        self.queues[receiver] = [entry for entry in queue if entry[0] > tick]
        ready.sort(key=lambda entry: entry[1])  # random order within a tick: reordering
        return [entry[2] for entry in ready]

    def in_flight(self) -> int:
        return sum(len(queue) for queue in self.queues.values())


# ----------------------------------------------------------------------------- hosts


@dataclass
class Write:
    """One local field write, as recorded by the battery."""

    writer: str
    node_id: int
    field: str
    record: LastModified
    value: Any


@dataclass
class Host:
    """One process: a replica with its own clock (offset and rate against simulation time)."""

    name: str
    role: ReplicaRole
    rng: random.Random
    offset_s: float = 0.0
    rate: float = 1.0
    replica: TreeReplica | None = None
    syncer: SyncTick | None = None
    incarnation: int = 0
    in_tree: set[int] = field(default_factory=set)
    steps_requested: int = 0
    resets_requested: int = 0
    tick: int = 0  # the simulation tick, for stamping what the network queues

    @property
    def key(self) -> str:
        return f"{self.name}#{self.incarnation}"

    def clock_s(self, tick: int) -> float:
        return self.offset_s + self.rate * tick * TICK_S

    def start(self, network: Network, tick: int) -> None:
        """A new process: new replica id, new clock."""
        self.incarnation += 1
        self.offset_s = self.rng.uniform(-5 * HOUR_S, 5 * HOUR_S)
        self.rate = self.rng.uniform(0.5, 1.5)
        replica = TreeReplica(self.role, self.rng.getrandbits(63) or 1, self.clock_s(tick))
        self.replica = replica
        self.in_tree = set()
        self.steps_requested = self.resets_requested = 0
        network.detach(self.key)
        network.attach(self.key)
        self.syncer = SyncTick(
            replica, lambda snapshot: network.send(self.key, codec.encode(snapshot), self.tick)
        )


# ----------------------------------------------------------------------------- checks


def check_tree(replica: TreeReplica, where: str) -> None:
    """The replica's tree is a tree: every node reachable once, both child lists agree."""
    tree = replica.tree
    if tree is None:
        return
    assert tree.root.id == replica.root_id, f"{where}: tree root {tree.root.id} != root id"
    assert tree.root.parent is None, f"{where}: the root has a parent"
    seen: set[int] = set()
    stack = [tree.root]
    while stack:
        state = stack.pop()
        assert state.id not in seen, f"{where}: node {state.id} reached twice"
        seen.add(state.id)
        assert replica.node(state.id) is state, f"{where}: node {state.id} not registered"
        assert state.id in tree
        assert state.definition.children == [child.definition for child in state.children], (
            f"{where}: definition.children of {state.id} differs from state.children"
        )
        assert len({id(child) for child in state.children}) == len(state.children)
        if state.definition.is_leaf:
            assert not state.children, f"{where}: leaf {state.id} has children"
        for child in state.children:
            assert child.parent is state, f"{where}: parent pointer of {child.id} is wrong"
            stack.append(child)
    assert len(tree) == len(seen), f"{where}: {len(tree)} registered, {len(seen)} reachable"


def shape(replica: TreeReplica) -> list[tuple[int, str, int, list[int]]]:
    return [
        (
            state.id,
            state.definition.json_type,
            state.parent.id if state.parent else 0,
            [child.id for child in state.children],
        )
        for state in replica.tree or ()
    ]


def content(replica: TreeReplica) -> dict[int, dict[str, tuple[Any, LastModified]]]:
    return {
        state.id: {
            name: (field.value, field.modified)
            for name, field in state.definition.fields.items()
            if isinstance(field, BidirectionalField)
        }
        for state in replica.tree or ()
    }


def execution(replica: TreeReplica) -> dict[str, tuple[Any, LastModified]]:
    return {
        name: (field.value, field.modified)  # type: ignore[union-attr]
        for name, field in replica.control.fields.items()
    }


def status(replica: TreeReplica) -> dict[int, dict[str, Any]]:
    return {state.id: state.values() for state in replica.tree or ()}


def field_record(replica: TreeReplica, node_id: int, name: str) -> LastModified | None:
    if node_id == EXECUTION:
        return replica.control.fields[name].modified  # type: ignore[union-attr]
    if replica.tree is None or node_id not in replica.tree:
        return None
    return replica.node(node_id).definition.fields[name].modified  # type: ignore[union-attr]


# ----------------------------------------------------------------------------- the battery


@dataclass
class Settings:
    ticks: int = 150
    quiet_ticks: int = 75  # > two complete header sets (every 30 ticks): lost headers heal
    operators: int = 3
    max_delay: int = 4
    tree: str = "door/RightPullDoor.json"


class Battery:
    """One seeded run. ``run`` raises AssertionError with the seed and the recent actions."""

    def __init__(self, seed: int, settings: Settings) -> None:
        self.seed = seed
        self.settings = settings
        self.rng = random.Random(seed)
        self.network = Network(random.Random(self.rng.getrandbits(64)), settings.max_delay)
        self.loader = BehaviorFileLoader()
        self.hosts = [Host("robot", ReplicaRole.ROBOT, random.Random(self.rng.getrandbits(64)))]
        self.hosts += [
            Host(f"op{index}", ReplicaRole.OPERATOR, random.Random(self.rng.getrandbits(64)))
            for index in range(1, settings.operators + 1)
        ]
        # the last operator joins late
        self.join_tick = {host.name: 0 for host in self.hosts}
        self.join_tick[self.hosts[-1].name] = self.rng.randint(20, settings.ticks - 20)
        self.writes: dict[int, list[Write]] = {}  # node id -> writes still to be honoured
        self.dead_steps = 0
        self.dead_resets = 0
        self.actions: deque[str] = deque(maxlen=40)
        self.tick = 0
        self.editing = True
        self.counts: dict[str, int] = {}
        self.loss = 0.0

    # ------------------------------------------------------------------ bookkeeping

    def log(self, host: Host, action: str) -> None:
        line = f"t{self.tick} {host.key}: {action}"
        self.actions.append(line)
        kind = action.split(" ", 1)[0]
        self.counts[kind] = self.counts.get(kind, 0) + 1
        if TRACE:
            print(line)

    def live(self) -> list[Host]:
        return [host for host in self.hosts if host.replica is not None]

    def record_write(self, host: Host, node_id: int, name: str) -> None:
        replica = host.replica
        assert replica is not None
        if node_id == EXECUTION:
            bidirectional = replica.control.fields[name]
        else:
            bidirectional = replica.node(node_id).definition.fields[name]
        assert isinstance(bidirectional, BidirectionalField)
        self.writes.setdefault(node_id, []).append(
            Write(host.key, node_id, name, bidirectional.modified, bidirectional.value)
        )

    def record_new_nodes(self, host: Host, root_id: int) -> None:
        assert host.replica is not None
        for state in host.replica.node(root_id).walk():
            for name, spec_field in state.definition.fields.items():
                if isinstance(spec_field, BidirectionalField):
                    self.record_write(host, state.id, name)

    def held_elsewhere(self, write: Write, gone: Host | None) -> bool:
        """Whether a live replica (other than ``gone``) holds this write or a newer one."""
        for host in self.live():
            if host is gone:
                continue
            record = field_record(host.replica, write.node_id, write.field)  # type: ignore[arg-type]
            if record is not None and record >= write.record:
                return True
        return False

    def forget_unshared(self, node_ids: set[int], gone: Host | None) -> None:
        """Nodes left a replica (deleted, replaced, detached by a merge, or the process died):
        writes to them that no other live replica holds died with them, legitimately."""
        for node_id in node_ids:
            writes = self.writes.get(node_id)
            if writes:
                self.writes[node_id] = [w for w in writes if self.held_elsewhere(w, gone)]

    # ------------------------------------------------------------------ local work

    def pick_node(self, replica: TreeReplica, rng: random.Random) -> Any:
        states = list(replica.tree or ())
        if rng.random() < 0.3:  # a few hot nodes, so edits race on the same fields
            return states[min(len(states) - 1, rng.randrange(3))]
        return rng.choice(states)

    def groups(self, replica: TreeReplica) -> list[Any]:
        return [state for state in replica.tree or () if not state.definition.is_leaf]

    def local_work(self, host: Host) -> None:
        replica = host.replica
        assert replica is not None
        rng = host.rng
        if not self.editing or rng.random() > 0.45:
            return
        for _ in range(rng.choice([1, 1, 1, 2, 3])):
            if host.role is ReplicaRole.ROBOT and rng.random() < 0.3:
                self.write_status(host, rng)
                continue
            if replica.tree is None:
                if host.role is ReplicaRole.OPERATOR and rng.random() < 0.3:
                    self.request(host, rng)
                continue
            action = rng.choices(
                [
                    "field",
                    "execution",
                    "insert",
                    "subtree",
                    "delete",
                    "move",
                    "reorder",
                    "replace-root",
                    "request",
                ],
                weights=[40, 8, 8, 3, 7, 10, 8, 0.4, 4],
            )[0]
            getattr(self, "do_" + action.replace("-", "_"))(host, replica, rng)

    def do_field(self, host: Host, replica: TreeReplica, rng: random.Random) -> None:
        state = self.pick_node(replica, rng)
        specs = state.definition.specs
        spec = specs[min(len(specs) - 1, rng.randrange(3))] if rng.random() < 0.3 else None
        spec = spec or rng.choice(specs)
        value = random_value(spec.value_type, rng)
        replica.set_field(state.id, spec.json_name, value)
        self.record_write(host, state.id, spec.json_name)
        self.log(host, f"field {state.id}.{spec.json_name} = {value!r:.40}")

    def do_execution(self, host: Host, replica: TreeReplica, rng: random.Random) -> None:
        spec = rng.choice(ExecutionControl.specs)
        value = random_value(spec.value_type, rng)
        replica.set_execution(spec.json_name, value)
        self.record_write(host, EXECUTION, spec.json_name)
        self.log(host, f"execution {spec.json_name} = {value!r}")

    def insert_under_random_group(
        self, host: Host, replica: TreeReplica, rng: random.Random, definition: Any, what: str
    ) -> None:
        parent = rng.choice(self.groups(replica))
        index = rng.randint(0, len(parent.children))
        state = replica.insert(definition, parent.id, index)
        self.record_new_nodes(host, state.id)
        self.log(host, f"{what} {state.id} ({definition.json_type}) under {parent.id}[{index}]")

    def do_insert(self, host: Host, replica: TreeReplica, rng: random.Random) -> None:
        row = rng.choice(NODE_TYPES)
        definition = row.definition_class(name=f"new {row.stem} {rng.randrange(1000)}")
        self.insert_under_random_group(host, replica, rng, definition, "insert")

    def do_subtree(self, host: Host, replica: TreeReplica, rng: random.Random) -> None:
        definition = self.loader.load(rng.choice(SUBTREES)).root
        self.insert_under_random_group(host, replica, rng, definition, "subtree")

    def do_delete(self, host: Host, replica: TreeReplica, rng: random.Random) -> None:
        candidates = [state for state in replica.tree or () if state.parent is not None]
        if not candidates:
            return
        state = rng.choice(candidates)
        replica.remove(state.id)
        self.log(host, f"delete {state.id}")

    def do_move(self, host: Host, replica: TreeReplica, rng: random.Random) -> None:
        candidates = [state for state in replica.tree or () if state.parent is not None]
        if not candidates:
            return
        state = rng.choice(candidates)
        parent = rng.choice(self.groups(replica))
        index = rng.randint(0, len(parent.children))
        try:
            replica.move(state.id, parent.id, index)
        except BehaviorTreeError:
            self.log(host, f"refused-move {state.id} under {parent.id}")
            return
        self.log(host, f"move {state.id} under {parent.id}[{index}]")

    def do_reorder(self, host: Host, replica: TreeReplica, rng: random.Random) -> None:
        parents = [state for state in self.groups(replica) if len(state.children) >= 2]
        if not parents:
            return
        parent = rng.choice(parents)
        child = rng.choice(parent.children)
        index = rng.randint(0, len(parent.children))
        replica.move(child.id, parent.id, index)
        self.log(host, f"reorder {child.id} in {parent.id} to {index}")

    def do_replace_root(self, host: Host, replica: TreeReplica, rng: random.Random) -> None:
        root = replica.replace_root(self.loader.load(rng.choice(SUBTREES)).root)
        self.record_new_nodes(host, root.id)
        self.log(host, f"replace-root {root.id}")

    def do_request(self, host: Host, replica: TreeReplica, rng: random.Random) -> None:
        self.request(host, rng)

    def request(self, host: Host, rng: random.Random) -> None:
        replica = host.replica
        robot = self.hosts[0].replica
        assert replica is not None and robot is not None
        if host.role is ReplicaRole.ROBOT or replica.id not in robot.statistics.peers:
            return  # requests before the robot knows us are for an earlier robot (by design)
        if rng.random() < 0.7:
            replica.request_manual_step()
            host.steps_requested += 1
            self.log(host, "manual-step")
        else:
            replica.request_failure_reset()
            host.resets_requested += 1
            self.log(host, "failure-reset")

    def write_status(self, host: Host, rng: random.Random) -> None:
        replica = host.replica
        assert replica is not None
        if replica.tree is None:
            return
        state = rng.choice(list(replica.tree))
        if rng.random() < 0.2:
            state.log(rng.choice(["INFO", "WARN"]), f"tick {self.tick}", replica.now_s)
            self.log(host, f"status-log {state.id}")
            return
        spec = rng.choice([spec for spec in state.specs if spec.owned_by_robot])
        setattr(state, spec.lcm_name, random_value(spec.value_type, rng))
        self.log(host, f"status {state.id}.{spec.json_name}")

    # ------------------------------------------------------------------ ticking

    def restart(self, host: Host) -> None:
        replica = host.replica
        assert replica is not None
        self.log(host, "restart")
        self.dead_steps += host.steps_requested
        self.dead_resets += host.resets_requested
        self.forget_unshared(host.in_tree | {EXECUTION}, gone=host)
        host.replica = None
        host.start(self.network, self.tick)
        self.log(host, f"started as {host.replica.id if host.replica else 0:#x}")

    def step_host(self, host: Host) -> None:
        if host.replica is None:
            if self.tick < self.join_tick[host.name]:
                return
            host.start(self.network, self.tick)
            self.log(host, "join")
        elif host.role is ReplicaRole.OPERATOR and self.editing and host.rng.random() < 0.006:
            self.restart(host)
        replica, syncer = host.replica, host.syncer
        assert replica is not None and syncer is not None
        for data in self.network.due(host.key, self.tick):
            try:
                replica.receive(codec.decode(data))
            except SyncMessageError as error:
                replica.reject(error)
        host.tick = self.tick
        clock_s = host.clock_s(self.tick)
        syncer.tick(clock_s, clock_s, lambda _: self.local_work(host))
        where = f"seed {self.seed}, tick {self.tick}, {host.key}"
        check_tree(replica, where)
        now_in_tree = {state.id for state in replica.tree or ()}
        self.forget_unshared(host.in_tree - now_in_tree, gone=host)
        host.in_tree = now_in_tree

    def run_tick(self) -> None:
        order = list(self.hosts)
        self.rng.shuffle(order)
        for host in order:
            self.step_host(host)
        self.tick += 1

    def run(self) -> None:
        settings = self.settings
        robot = self.hosts[0]
        robot.start(self.network, 0)
        assert robot.replica is not None
        root = robot.replica.replace_root(self.loader.load(settings.tree).root)
        self.record_new_nodes(robot, root.id)
        self.loss = self.network.loss = self.rng.uniform(0.0, 0.3)
        self.network.duplication = self.rng.uniform(0.0, 0.2)
        try:
            while self.tick < settings.ticks:
                self.run_tick()
            self.editing = False
            self.network.loss = self.network.duplication = 0.0
            while self.tick < settings.ticks + settings.quiet_ticks:
                self.run_tick()
            self.check_converged()
        except AssertionError as error:
            recent = "\n  ".join(self.actions)
            raise AssertionError(
                f"replication battery failed for seed {self.seed} (loss "
                f"{self.loss:.2f}, tick {self.tick}): {error}\n"
                f"replay: BATTERY_SEED={self.seed} .venv/bin/python -m pytest "
                f"tests/behaviors/sync/test_replication_battery.py -q -p no:cacheprovider"
                f"{' -m slow' if settings.ticks > Settings.ticks else ''}\n"
                f"recent actions:\n  {recent}"
            ) from error

    # ------------------------------------------------------------------ the verdict

    def check_converged(self) -> None:
        hosts = self.live()
        robot = hosts[0].replica
        assert robot is not None and hosts[0].role is ReplicaRole.ROBOT
        assert robot.tree is not None, "the robot lost its tree"
        for host in hosts[1:]:
            replica = host.replica
            assert replica is not None
            assert replica.root_id == robot.root_id, f"{host.key}: root differs"
            assert shape(replica) == shape(robot), f"{host.key}: topology differs"
            assert content(replica) == content(robot), f"{host.key}: field values differ"
            assert execution(replica) == execution(robot), f"{host.key}: execution differs"
            assert status(replica) == status(robot), f"{host.key}: mirrored status differs"
            assert replica.waiting_for_data == set(), f"{host.key}: still waiting for data"
            assert dict(replica.statistics.rejected) == {}
        assert robot.waiting_for_data == set()
        assert dict(robot.statistics.rejected) == {}
        final = content(robot)
        final[EXECUTION] = execution(robot)
        checked = 0
        for node_id, writes in self.writes.items():
            fields = final.get(node_id)
            if fields is None:
                continue  # the node was deleted (or its subtree, or the tree was replaced)
            for write in writes:
                value, record = fields[write.field]
                assert record >= write.record, (
                    f"write lost: {write} but the field ends as {value!r} with {record}"
                )
                if record == write.record:
                    assert value == write.value, f"same record, other value: {write} vs {value!r}"
                checked += 1
        assert checked > 0
        # one-shot requests: applied at most once each; all of those from live operators
        alive_steps = sum(host.steps_requested for host in hosts)
        alive_resets = sum(host.resets_requested for host in hosts)
        steps, resets = robot.control.manual_step, robot.control.failure_reset
        assert alive_steps <= steps.pending <= alive_steps + self.dead_steps
        assert alive_resets <= resets.pending <= alive_resets + self.dead_resets
        # and never replayed later
        taken = 0
        while steps.take():
            taken += 1
        for _ in range(3):
            self.run_tick()
        assert not steps.take(), "a manual step was replayed"
        assert shape(hosts[1].replica) == shape(robot)  # type: ignore[arg-type]


def run_battery(seed: int, settings: Settings) -> Battery:
    battery = Battery(seed, settings)
    battery.run()
    return battery


@pytest.mark.parametrize(
    "seed",
    [
        pytest.param(seed, marks=[pytest.mark.slow] if index >= QUICK_SEEDS else [])
        for index, seed in enumerate(FAST_SEEDS)
    ],
)
def test_replicas_converge_and_keep_every_edit(seed: int) -> None:
    battery = run_battery(seed, Settings())

    assert battery.counts.get("field", 0) > 20
    assert battery.network.sent > 500


@pytest.mark.slow
@pytest.mark.parametrize("seed", SLOW_SEEDS)
def test_replicas_converge_and_keep_every_edit_heavy(seed: int) -> None:
    # delays of up to 8 ticks per hop: a header set (30 ticks), a request and its payload
    # can take 30 + 3 * 8 ticks to heal a loss, so the quiet phase is longer than the fast one's
    run_battery(
        seed, Settings(ticks=400, quiet_ticks=90, max_delay=8, tree="door/DoorTraversal.json")
    )


@pytest.mark.slow
def test_battery_exercises_every_kind_of_action() -> None:
    # the fast seeds together must have done everything the battery claims to cover
    counts: dict[str, int] = {}
    for seed in FAST_SEEDS[:8] if not _env_seed else FAST_SEEDS:
        for kind, count in run_battery(seed, Settings(ticks=120)).counts.items():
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
    }
    if not _env_seed:
        expected.add("replace-root")
    assert expected <= set(counts), f"never done: {expected - set(counts)}; done: {counts}"


def test_sync_tick_publishes_once_and_advances_the_update_number() -> None:
    replica = TreeReplica(ReplicaRole.OPERATOR, 5)
    sent: list[TreeSnapshot] = []
    snapshot = SyncTick(replica, sent.append).tick(10.0, 10.0)
    assert sent == [snapshot] and isinstance(codec.encode(snapshot), bytes)
    assert replica.update_number == 1
