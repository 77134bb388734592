"""One randomized replication schedule: a robot and operators editing one tree over a bad network.

The robot and the operators tick through ``SyncTick`` and send every snapshot through
``tree_message_codec`` as bytes over a ``SimulatedNetwork``. Each does random local work: field
edits of every value type, execution fields, inserts, subtree loads, deletes, moves, reorders,
root replacement, one-shot requests and (robot) status. The last operator joins late; operators
restart (a new process: new replica id, new clock); every clock is offset and runs off-rate.
Then the edits stop and the network turns reliable, and the replicas get a bounded number of
ticks to agree. Every write is recorded; one that a surviving replica held must not be lost
except to a newer write of the same field.
"""

from __future__ import annotations

import random
from collections import deque
from collections.abc import Callable
from typing import Any

from behaviors.errors import BehaviorTreeError
from behaviors.fields.bidirectional_field import BidirectionalField
from behaviors.fields.replica_role import ReplicaRole
from behaviors.io import BehaviorFileLoader
from behaviors.registry.node_registry import NODE_TYPES
from behaviors.sync import tree_message_codec as codec
from behaviors.sync.battery.battery_host import BatteryHost
from behaviors.sync.battery.battery_settings import BatterySettings
from behaviors.sync.battery.random_values import random_value
from behaviors.sync.battery.recorded_write import EXECUTION, RecordedWrite
from behaviors.sync.battery.replica_views import (
    content,
    disagreement,
    execution,
    field_record,
    tree_problem,
)
from behaviors.sync.battery.schedule_result import ScheduleResult
from behaviors.sync.battery.simulated_network import SimulatedNetwork
from behaviors.sync.sync_message_error import SyncMessageError
from behaviors.sync.tree_replica import TreeReplica
from behaviors.tree.execution_control import ExecutionControl

SUBTREES = (
    "gestures/Wave.json",
    "gestures/Stretch.json",
    "look/LookAround.json",
    "table/ApproachTable.json",
    "walk/WalkSquare.json",
)
ACTIONS = (
    "field",
    "execution",
    "insert",
    "subtree",
    "delete",
    "move",
    "reorder",
    "replace-root",
    "request",
)
ACTION_WEIGHTS = (40, 8, 8, 3, 7, 10, 8, 0.4, 4)


class _Broken(Exception):
    """A replica's tree stopped being a tree: the schedule ends there."""


class ReplicationSchedule:
    """One seeded schedule; ``run`` returns its verdict (it raises only on bugs of its own).

    Args:
        seed: the seed; the same seed and settings replay the same schedule.
        settings: the schedule's knobs.
        loader: loads the library trees (shared between schedules to save reading files).
        trace: called with every action line, for replaying a failure.
    """

    def __init__(
        self,
        seed: int,
        settings: BatterySettings | None = None,
        loader: BehaviorFileLoader | None = None,
        trace: Callable[[str], None] | None = None,
    ) -> None:
        self.seed = seed
        self.settings = settings = settings or BatterySettings()
        self.rng = random.Random(seed)
        self.network = SimulatedNetwork(
            random.Random(self.rng.getrandbits(64)), settings.max_delay, codec.decode
        )
        self.loader = loader or BehaviorFileLoader()
        self.trace = trace
        self.hosts = [
            BatteryHost("robot", ReplicaRole.ROBOT, random.Random(self.rng.getrandbits(64)))
        ]
        self.hosts += [
            BatteryHost(f"op{index}", ReplicaRole.OPERATOR, random.Random(self.rng.getrandbits(64)))
            for index in range(1, settings.operators + 1)
        ]
        self.join_tick = {host.name: 0 for host in self.hosts}
        self.join_tick[self.hosts[-1].name] = self.rng.randint(20, settings.ticks - 20)
        self.writes: dict[int, list[RecordedWrite]] = {}  # node id -> writes still to honour
        self.dead_steps = 0
        self.dead_resets = 0
        self.actions: deque[str] = deque(maxlen=40)
        self.counts: dict[str, int] = {}
        self.tick = 0
        self.editing = True
        self.loss = self.duplication = 0.0

    # ------------------------------------------------------------------ bookkeeping

    def log(self, host: BatteryHost, action: str) -> None:
        line = f"t{self.tick} {host.key}: {action}"
        self.actions.append(line)
        kind = action.split(" ", 1)[0]
        self.counts[kind] = self.counts.get(kind, 0) + 1
        if self.trace is not None:
            self.trace(line)

    def live(self) -> list[BatteryHost]:
        return [host for host in self.hosts if host.replica is not None]

    def record_write(self, host: BatteryHost, node_id: int, name: str) -> None:
        replica = host.replica
        assert replica is not None
        holder = replica.control if node_id == EXECUTION else replica.node(node_id).definition
        written = holder.fields[name]
        assert isinstance(written, BidirectionalField)
        self.writes.setdefault(node_id, []).append(
            RecordedWrite(host.key, node_id, name, written.modified, written.value)
        )

    def record_new_nodes(self, host: BatteryHost, root_id: int) -> None:
        assert host.replica is not None
        for state in host.replica.node(root_id).walk():
            for name, spec_field in state.definition.fields.items():
                if isinstance(spec_field, BidirectionalField):
                    self.record_write(host, state.id, name)

    def held_elsewhere(self, write: RecordedWrite, gone: BatteryHost | None) -> bool:
        """Whether a live replica (other than ``gone``) holds this write or a newer one."""
        for host in self.live():
            if host is gone:
                continue
            replica = host.replica
            assert replica is not None
            record = field_record(replica, write.node_id, write.field)
            if record is not None and record >= write.record:
                return True
        return False

    def forget_unshared(self, node_ids: set[int], gone: BatteryHost | None) -> None:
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

    def local_work(self, host: BatteryHost) -> None:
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
            action = rng.choices(ACTIONS, weights=ACTION_WEIGHTS)[0]
            getattr(self, "do_" + action.replace("-", "_"))(host, replica, rng)

    def do_field(self, host: BatteryHost, replica: TreeReplica, rng: random.Random) -> None:
        state = self.pick_node(replica, rng)
        specs = state.definition.specs
        spec = specs[min(len(specs) - 1, rng.randrange(3))] if rng.random() < 0.3 else None
        spec = spec or rng.choice(specs)
        value = random_value(spec.value_type, rng)
        replica.set_field(state.id, spec.json_name, value)
        self.record_write(host, state.id, spec.json_name)
        self.log(host, f"field {state.id}.{spec.json_name} = {value!r:.40}")

    def do_execution(self, host: BatteryHost, replica: TreeReplica, rng: random.Random) -> None:
        spec = rng.choice(ExecutionControl.specs)
        value = random_value(spec.value_type, rng)
        replica.set_execution(spec.json_name, value)
        self.record_write(host, EXECUTION, spec.json_name)
        self.log(host, f"execution {spec.json_name} = {value!r}")

    def insert_under_random_group(
        self,
        host: BatteryHost,
        replica: TreeReplica,
        rng: random.Random,
        definition: Any,
        what: str,
    ) -> None:
        parent = rng.choice(self.groups(replica))
        index = rng.randint(0, len(parent.children))
        state = replica.insert(definition, parent.id, index)
        self.record_new_nodes(host, state.id)
        self.log(host, f"{what} {state.id} ({definition.json_type}) under {parent.id}[{index}]")

    def do_insert(self, host: BatteryHost, replica: TreeReplica, rng: random.Random) -> None:
        row = rng.choice(NODE_TYPES)
        definition = row.definition_class(name=f"new {row.stem} {rng.randrange(1000)}")
        self.insert_under_random_group(host, replica, rng, definition, "insert")

    def do_subtree(self, host: BatteryHost, replica: TreeReplica, rng: random.Random) -> None:
        definition = self.loader.load(rng.choice(SUBTREES)).root
        self.insert_under_random_group(host, replica, rng, definition, "subtree")

    def do_delete(self, host: BatteryHost, replica: TreeReplica, rng: random.Random) -> None:
        candidates = [state for state in replica.tree or () if state.parent is not None]
        if not candidates:
            return
        state = rng.choice(candidates)
        replica.remove(state.id)
        self.log(host, f"delete {state.id}")

    def do_move(self, host: BatteryHost, replica: TreeReplica, rng: random.Random) -> None:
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

    def do_reorder(self, host: BatteryHost, replica: TreeReplica, rng: random.Random) -> None:
        parents = [state for state in self.groups(replica) if len(state.children) >= 2]
        if not parents:
            return
        parent = rng.choice(parents)
        child = rng.choice(parent.children)
        index = rng.randint(0, len(parent.children))
        replica.move(child.id, parent.id, index)
        self.log(host, f"reorder {child.id} in {parent.id} to {index}")

    def do_replace_root(self, host: BatteryHost, replica: TreeReplica, rng: random.Random) -> None:
        root = replica.replace_root(self.loader.load(rng.choice(SUBTREES)).root)
        self.record_new_nodes(host, root.id)
        self.log(host, f"replace-root {root.id}")

    def do_request(self, host: BatteryHost, replica: TreeReplica, rng: random.Random) -> None:
        self.request(host, rng)

    def request(self, host: BatteryHost, rng: random.Random) -> None:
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

    def write_status(self, host: BatteryHost, rng: random.Random) -> None:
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

    def start(self, host: BatteryHost) -> None:
        host.start(self.network, self.tick, self.settings.max_skew_s)

    def restart(self, host: BatteryHost) -> None:
        self.log(host, "restart")
        self.dead_steps += host.steps_requested
        self.dead_resets += host.resets_requested
        self.forget_unshared(host.in_tree | {EXECUTION}, gone=host)
        host.replica = None
        self.start(host)
        self.log(host, f"started as {host.replica.id if host.replica else 0:#x}")

    def step_host(self, host: BatteryHost) -> None:
        if host.replica is None:
            if self.tick < self.join_tick[host.name]:
                return
            self.start(host)
            self.log(host, "late-join" if self.join_tick[host.name] else "join")
        elif (
            host.role is ReplicaRole.OPERATOR
            and self.editing
            and host.rng.random() < self.settings.restart_probability
        ):
            self.restart(host)
        replica, syncer = host.replica, host.syncer
        assert replica is not None and syncer is not None
        for publication in self.network.due(host.key, self.tick):
            try:
                replica.receive(publication.decoded())
            except SyncMessageError as error:
                replica.reject(error)
        host.tick = self.tick
        clock_s = host.clock_s(self.tick)
        syncer.tick(clock_s, clock_s, lambda _: self.local_work(host))
        problem = tree_problem(replica)
        if problem is not None:
            raise _Broken(f"tick {self.tick}, {host.key}: {problem}")
        now_in_tree = {state.id for state in replica.tree or ()}
        self.forget_unshared(host.in_tree - now_in_tree, gone=host)
        host.in_tree = now_in_tree

    def run_tick(self) -> None:
        order = list(self.hosts)
        self.rng.shuffle(order)
        for host in order:
            self.step_host(host)
        self.tick += 1

    # ------------------------------------------------------------------ the verdict

    def agreement_problem(self) -> str | None:
        """Why the live replicas do not (yet) hold the robot's tree, or None when they do."""
        hosts = self.live()
        robot = hosts[0].replica
        assert robot is not None and hosts[0].role is ReplicaRole.ROBOT
        if robot.tree is None:
            return "the robot lost its tree"
        if robot.waiting_for_data:
            return f"robot: still waiting for data of {sorted(robot.waiting_for_data)}"
        for host in hosts:
            rejected = dict(host.replica.statistics.rejected)  # type: ignore[union-attr]
            if rejected:
                return f"{host.key}: rejected messages {rejected}"
        for host in hosts[1:]:
            problem = disagreement(robot, host.replica)  # type: ignore[arg-type]
            if problem is not None:
                return f"{host.key}: {problem}"
        return None

    def lost_writes(self) -> tuple[list[str], int]:
        """The writes lost on the robot (described), and how many writes were checked."""
        robot = self.hosts[0].replica
        assert robot is not None
        final = content(robot)
        final[EXECUTION] = execution(robot)
        lost, checked = [], 0
        for node_id, writes in self.writes.items():
            fields = final.get(node_id)
            if fields is None:
                continue  # the node was deleted (or its subtree, or the tree was replaced)
            for write in writes:
                value, record = fields[write.field]
                if record < write.record:
                    lost.append(f"write lost: {write}; the field ends as {value!r}, {record}")
                elif record == write.record and value != write.value:
                    lost.append(f"same record, other value: {write} vs {value!r}")
                checked += 1
        return lost, checked

    def request_problem(self) -> str | None:
        """Whether each one-shot request was applied at most once, and every one from a live
        operator was; then that none is replayed later."""
        hosts = self.live()
        robot = hosts[0].replica
        assert robot is not None
        alive_steps = sum(host.steps_requested for host in hosts)
        alive_resets = sum(host.resets_requested for host in hosts)
        steps, resets = robot.control.manual_step, robot.control.failure_reset
        if not alive_steps <= steps.pending <= alive_steps + self.dead_steps:
            return (
                f"manual steps pending {steps.pending}, requested {alive_steps} by live "
                f"operators and {self.dead_steps} by restarted ones"
            )
        if not alive_resets <= resets.pending <= alive_resets + self.dead_resets:
            return (
                f"failure resets pending {resets.pending}, requested {alive_resets} by live "
                f"operators and {self.dead_resets} by restarted ones"
            )
        while steps.take():
            pass
        for _ in range(3):
            self.run_tick()
        if steps.take():
            return "a manual step was replayed"
        return None

    def quiet_until_agreed(self, first_tick: int, ticks: int) -> str | None:
        """Check for agreement, ticking between checks, up to ``ticks`` ticks (the first before
        the first check when ``first_tick``); None once agreed, else the last problem."""
        if first_tick:
            self.run_tick()
            ticks -= 1
        problem = self.agreement_problem()
        while problem is not None and ticks > 0:
            self.run_tick()
            ticks -= 1
            problem = self.agreement_problem()
        return problem

    def run(self) -> ScheduleResult:
        """Edit under the bad network, go quiet, wait (bounded) for agreement, and judge."""
        settings = self.settings
        problems: list[str] = []
        ticks_to_converge: int | None = None
        lost: list[str] = []
        checked = 0
        try:
            robot = self.hosts[0]
            self.start(robot)
            assert robot.replica is not None
            root = robot.replica.replace_root(self.loader.load(settings.tree).root)
            self.record_new_nodes(robot, root.id)
            self.loss = self.network.loss = self.rng.uniform(0.0, settings.max_loss)
            self.duplication = self.network.duplication = self.rng.uniform(
                0.0, settings.max_duplication
            )
            while self.tick < settings.ticks:
                self.run_tick()
            self.editing = False
            self.network.loss = self.network.duplication = 0.0
            # agreement once everything sent before it has arrived: a delivery that was still on
            # its way when the replicas first agreed (an old header, say) may make one ask for a
            # payload again, which it then gets; the verdict is the agreement after that
            problem = self.quiet_until_agreed(1, settings.quiet_ticks)
            if problem is None:
                first = self.tick
                for _ in range(settings.settle_ticks):
                    self.run_tick()
                quiet_left = settings.quiet_ticks - (self.tick - settings.ticks)
                problem = self.quiet_until_agreed(0, max(quiet_left, 0))
                if problem is not None:
                    problem = f"agreed at quiet tick {first - settings.ticks}, then {problem}"
            if problem is not None:
                problems.append(f"not agreed after {settings.quiet_ticks} quiet ticks: {problem}")
            else:
                ticks_to_converge = self.tick - settings.ticks
            lost, checked = self.lost_writes()
            if checked == 0:
                problems.append("no write survived to be checked")
            if not problems:
                problem = self.request_problem()
                if problem is not None:
                    problems.append(problem)
        except _Broken as error:
            problems.append(f"broken tree: {error}")
        return ScheduleResult(
            seed=self.seed,
            converged=not problems,
            ticks_to_converge=ticks_to_converge,
            lost_edits=len(lost),
            writes_checked=checked,
            problems=tuple(problems + lost[:5]),
            loss=self.loss,
            duplication=self.duplication,
            sent=self.network.sent,
            actions=dict(self.counts),
            recent_actions=tuple(self.actions),
        )
