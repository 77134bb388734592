"""The execution model: the tree as one sequence of leaves with a next execution index."""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Any

from behaviors.fields.last_modified import LastModified
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.control.fallback_node_state import FallbackNodeState
from behaviors.nodes.control.goto_node_state import GotoNodeState
from behaviors.tree.behavior_tree import BehaviorTree
from behaviors.tree.execution_control import ExecutionControl
from behaviors.tree.node_references import NEXT, resolve_goto, waited_leaf
from robot.behavior.action_executor import ActionExecutor
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.executor_table import executor_for
from robot.behavior.node_executor import NodeExecutor

LOG = logging.getLogger(__name__)

OPERATOR_STOP_REASON = "by the operator"
"""Why a leaf stopped by the operator's stop request stopped, in its log and its parent's."""


@dataclass(frozen=True)
class _FallbackSpan:
    """Where a fallback's leaves are: [first, last], its try group [first, try_end]."""

    state: FallbackNodeState
    first: int
    last: int
    try_end: int


class RootExecutor:
    """Runs a tree: every node updated every tick, leaves started in depth-first order.

    - The next execution index points at the next leaf to start; the operator, the sequence, a
      goto or a fallback moves it. Edits to the tree keep the same leaf next.
    - A leaf waits for the leaf its ``executeAfterAction`` names (``waited_leaf``). With
      concurrency enabled, the leaves from the next index whose dependency lies before them
      start together as one group; with it disabled, one leaf at a time.
    - Automatic execution starts groups until the end or a failure; without it, each manual
      step request starts one leaf.
    - A failed leaf stops automatic execution and leaves the index on it, unless it is in a
      fallback's try: then execution jumps to the fallback's first catch leaf. The try is the
      first concurrent group of the fallback's leaves, or all leaves of its first child when
      that is a subtree. A try that succeeds skips the catch leaves. Fallbacks nest: the
      innermost fallback still trying catches.
    - A goto continues at the first leaf at or under its target and completes at once; a
      missing target fails it. Checkpoints complete at once. A node's update may request a
      run from a node (``ExecutionContext.goto_request``, used by AI2R): the index moves there
      after the updates, failure flags clear and automatic execution turns on; an ``entry``
      hook may stop automatic execution (``ExecutionContext.stop_automatic_execution``).
    - In preview mode, leaves compute what they would do, command nothing, and complete.
    - Leaves under an inactive node (``isActive`` false) are skipped. A control node's executor
      may redirect the next leaf (``entry``) or forbid starting it, which fails it (``veto``).
    - An exception inside an executor fails that node with its message in the node's log.
    - A running leaf that is interrupted gets ``stop(reason)``, which cancels what it
      commanded, and its log and its nearest remaining ancestor's log say why: its node was
      deleted, a goto or a goto request (AI2R) moved execution elsewhere while it ran, or the
      operator stopped execution.
    - An operator's stop request (``ExecutionControl.stop``) stops every executing leaf and
      pauses: automatic execution turns off and the index goes back to the first leaf
      stopped, so that turning automatic execution on again (or a manual step) runs it again.
      The root's log says what was stopped.

    Attributes:
        events: ("started" | "succeeded" | "failed" | "stopped", leaf) in the order they
            happened, for progress reports; the caller empties it.

    Args:
        tree: the robot replica's tree (its topology may change between ticks).
        control: the root's execution fields.
    """

    def __init__(self, tree: BehaviorTree, control: ExecutionControl) -> None:
        self.tree = tree
        self.control = control
        self.executors: dict[int, NodeExecutor[Any]] = {}
        self.leaves: list[ActionNodeState] = []
        self.executing: set[int] = set()
        self._signature: tuple[object, ...] = ()
        self._index_of: dict[int, int] = {}
        self._waited: list[int | None] = []
        self._spans: list[_FallbackSpan] = []
        self._next_leaf_id: int | None = None
        self._index_record: LastModified | None = None
        self._try_failed: set[int] = set()
        self._now_s = 0.0
        self._parent_ids: dict[int, int] = {}
        self._seen_changes: tuple[int, int] | None = None
        self._seen_rebinds = -1
        self._updating: list[NodeExecutor[Any]] = []
        self._checking: list[tuple[ActionNodeState, ActionExecutor[Any]]] = []
        self._entries: list[list[NodeExecutor[Any]]] = []
        self._vetoes: list[list[NodeExecutor[Any]]] = []
        self._spans_of: list[list[_FallbackSpan]] = []
        self._spans_from: dict[int, list[_FallbackSpan]] = {}
        self._leaf_from: dict[int, int] = {}
        self._marked: list[ActionNodeState] = []
        self._all_status_due = True
        self.events: list[tuple[str, ActionNodeState]] = []
        self._refresh_structure(None)

    # ----------------------------------------------------------------------------- structure

    def _refresh_structure(self, context: ExecutionContext | None) -> None:
        """Rebuild what depends on the tree's shape, names and dependencies when they changed.

        The tree counts its topology edits and definition writes, so a tick that sees the same
        counts knows nothing here changed without visiting a node.
        """
        changes = (self.tree.changes.topology, self.tree.changes.definitions)
        if changes != self._seen_changes:
            self._seen_changes = changes
            self._take_structure(context)
        if NodeExecutor.rebinds != self._seen_rebinds:
            self._index_lookups(list(self.tree))

    def _take_structure(self, context: ExecutionContext | None) -> None:
        signature = tuple(
            (
                state.id,
                state.parent.id if state.parent else 0,
                state.name,
                getattr(state.definition, "execute_after_action", None),
            )
            for state in self.tree
        )
        if signature == self._signature:
            return
        self._signature = signature
        states = list(self.tree)
        alive = {state.id for state in states}
        for gone in sorted(set(self.executors) - alive):
            executor = self.executors.pop(gone)
            if gone in self.executing and context is not None:
                assert isinstance(executor, ActionExecutor)
                self._stop(executor, context, "deleted from the tree", self._survivor(gone, alive))
        self.executing &= alive
        self._parent_ids = {
            state.id: state.parent.id for state in states if state.parent is not None
        }
        for state in states:
            if state.id not in self.executors:
                self.executors[state.id] = executor_for(state)
        self.leaves = [state for state in states if isinstance(state, ActionNodeState)]
        self._index_of = {leaf.id: index for index, leaf in enumerate(self.leaves)}
        root = self.tree.root.definition
        by_definition = {id(leaf.definition): index for index, leaf in enumerate(self.leaves)}
        self._waited = []
        for leaf in self.leaves:
            waited = waited_leaf(root, leaf.definition)
            self._waited.append(by_definition.get(id(waited)) if waited is not None else None)
        self._spans = []
        for state in states:
            if isinstance(state, FallbackNodeState):
                indices = [
                    self._index_of[node.id] for node in state.walk() if node.id in self._index_of
                ]
                if indices:
                    first, last = indices[0], indices[-1]
                    attempt = state.children[0]
                    if isinstance(attempt, ActionNodeState):
                        try_end = self._group(first, limit=last)[-1]
                    else:  # a subtree to try: all of its leaves (a nested fallback included)
                        try_end = max(
                            self._index_of[node.id]
                            for node in attempt.walk()
                            if node.id in self._index_of
                        )
                    self._spans.append(_FallbackSpan(state, first, last, try_end))
        self._index_lookups(states)

    def _index_lookups(self, states: list[NodeState]) -> None:
        """Per-leaf tables, so that a tick touches only the leaves it runs or starts: the
        executors with an ``update`` or ``can_execute`` of their own, each leaf's ancestors that
        redirect or forbid it, the fallbacks each leaf is tried in, and the first leaf at or
        after every node."""
        self._seen_rebinds = NodeExecutor.rebinds
        self._updating = [
            executor
            for executor in self.executors.values()
            if executor.overrides("update", NodeExecutor)
        ]
        self._checking = []
        self._entries, self._vetoes = [], []
        for leaf in self.leaves:
            executor = self.executors[leaf.id]
            assert isinstance(executor, ActionExecutor)
            if executor.overrides("can_execute", ActionExecutor):
                self._checking.append((leaf, executor))
            ancestors = [self.executors[node.id] for node in self._ancestors(leaf)]
            self._entries.append(
                [each for each in ancestors if each.overrides("entry", NodeExecutor)]
            )
            self._vetoes.append(
                [each for each in ancestors if each.overrides("veto", NodeExecutor)]
            )
        self._spans_of = [[] for _ in self.leaves]
        self._spans_from = {}
        for span in self._spans:
            for index in range(span.first, span.try_end + 1):
                self._spans_of[index].append(span)
            self._spans_from.setdefault(span.first, []).append(span)
        self._leaf_from = {}
        following = len(self.leaves)
        for state in reversed(states):
            following = self._index_of.get(state.id, following)
            self._leaf_from[state.id] = following
        self._all_status_due = True

    def _first_leaf_at_or_after(self, node: NodeState) -> int:
        """Index of the first leaf at or under ``node``, else of the first leaf after it."""
        index = self._leaf_from.get(node.id)
        if index is not None and node.id in self.tree and self.tree.node(node.id) is node:
            return index
        order = list(self.tree)
        position = next(i for i, state in enumerate(order) if state is node)
        for state in order[position:]:
            if state.id in self._index_of:
                return self._index_of[state.id]
        return len(self.leaves)

    # ----------------------------------------------------------------------------- the index

    @property
    def next_index(self) -> int:
        """The next execution index."""
        return int(self.control.next_execution_index)

    def _set_next_index(self, index: int) -> None:
        index = max(0, min(index, len(self.leaves)))
        if index != self.next_index:
            self.control.next_execution_index = index
        self._index_record = self.control.modified("nextExecutionIndex")
        self._next_leaf_id = self.leaves[index].id if index < len(self.leaves) else None

    def _follow_index(self) -> None:
        """Keep the same leaf next through edits; take the index when a peer set it."""
        if self._index_record != self.control.modified("nextExecutionIndex"):
            self._set_next_index(self.next_index)  # set by an operator: that leaf is next
        elif self._next_leaf_id in self._index_of:
            self._set_next_index(self._index_of[self._next_leaf_id])  # type: ignore[index]
        else:
            self._set_next_index(self.next_index)  # the next leaf was deleted: its successor

    # ----------------------------------------------------------------------------- ticking

    @property
    def finished(self) -> bool:
        """Whether every leaf has run: the index is past the end and nothing executes."""
        return self.next_index >= len(self.leaves) and not self.executing

    def tick(self, context: ExecutionContext) -> None:
        """One tick: update every node, advance running leaves, start what may start."""
        self._now_s = context.now_s
        self._refresh_structure(context)
        self._follow_index()
        while self.control.failure_reset.take():
            for leaf in self.leaves:
                leaf.has_failed = False
            self._try_failed.clear()
        while self.control.stop.take():
            self._take_stop_request(context)
        context.next_leaf = (
            self.leaves[self.next_index] if self.next_index < len(self.leaves) else None
        )
        context.automatic_execution = bool(self.control.automatic_execution)
        context.goto_request = None
        for executor in self._updating:  # the others' update does nothing
            try:
                executor.update(context)
            except Exception as error:  # an executor's bug or bad input fails its node, not us
                self._fail(executor, error)
        if context.goto_request is not None:
            self._take_goto_request(context.goto_request, context)
            context.goto_request = None
        for leaf_id in sorted(self.executing, key=self._index_of.__getitem__):
            self._step(self.executors[leaf_id], context)  # type: ignore[arg-type]
        for _ in range(len(self.leaves) + 1):
            if not self._start_next(context):
                break
        self._write_status(context)

    def _write_status(self, context: ExecutionContext) -> None:
        """Every leaf's next-for-execution and can-execute flags.

        After a change of structure every leaf is written; otherwise only the leaves whose flag
        can have changed: those entering or leaving the next group, and those whose executor
        has a ``can_execute`` of its own (the others' is always true).
        """
        upcoming = self._group(self.next_index) if self.next_index < len(self.leaves) else []
        marked = [self.leaves[index] for index in upcoming]
        if self._all_status_due:
            self._all_status_due = False
            for leaf in self.leaves:
                executor = self.executors[leaf.id]
                assert isinstance(executor, ActionExecutor)
                leaf.is_next_for_execution = leaf in marked
                leaf.can_execute = bool(
                    self._guarded(executor, lambda executor=executor: executor.can_execute(context))
                )
        else:
            for leaf in self._marked:
                if leaf not in marked:
                    leaf.is_next_for_execution = False
            for leaf in marked:
                if not leaf.is_next_for_execution:
                    leaf.is_next_for_execution = True
            for leaf, executor in self._checking:
                able = bool(
                    self._guarded(executor, lambda executor=executor: executor.can_execute(context))
                )
                if able != leaf.can_execute:
                    leaf.can_execute = able
        self._marked = marked

    def _group(self, start: int, limit: int | None = None) -> list[int]:
        """The leaves that start together from ``start`` (one leaf without concurrency)."""
        end = len(self.leaves) - 1 if limit is None else limit
        group = [start]
        if not self.control.concurrency_enabled or isinstance(self.leaves[start], GotoNodeState):
            return group
        for index in range(start + 1, end + 1):
            waited = self._waited_active(index)
            if waited is not None and waited >= start or self._inactive(self.leaves[index]):
                break
            group.append(index)
            if isinstance(self.leaves[index], GotoNodeState):
                break
        return group

    def _waited_active(self, index: int) -> int | None:
        """The leaf ``index`` waits for; past a skipped (inactive) one, the leaf that one waits
        for, so a branch's first leaf waits for what precedes the branches, not for the last
        leaf of a branch not taken."""
        waited = self._waited[index]
        for _ in range(len(self.leaves)):
            if waited is None or not self._inactive(self.leaves[waited]):
                return waited
            waited = self._waited[waited]
        return waited

    def _entry_index(self, index: int, context: ExecutionContext) -> int:
        """The next leaf after skipping inactive branches and following redirects of ancestors."""
        for _ in range(len(self.leaves) + 1):
            while index < len(self.leaves) and self._inactive(self.leaves[index]):
                index += 1
            if index >= len(self.leaves):
                return index
            leaf = self.leaves[index]
            target = None
            for executor in self._entries[index]:
                found = self._guarded(executor, lambda e=executor: e.entry(leaf, context))
                if isinstance(found, NodeState):
                    target = found
                    break
            if target is None:
                if self._inactive(leaf):
                    # an entry hook chose a branch this leaf is not on
                    continue
                return index
            redirected = self._first_leaf_at_or_after(target)
            if redirected == index:
                return index
            index = redirected
        return index

    def _veto(self, index: int, context: ExecutionContext) -> str | None:
        leaf = self.leaves[index]
        for executor in self._vetoes[index]:
            reason = self._guarded(executor, lambda e=executor: e.veto(leaf, context))
            if isinstance(reason, str):
                return reason
        return None

    @staticmethod
    def _ancestors(leaf: NodeState) -> list[NodeState]:
        ancestors = []
        node = leaf.parent
        while node is not None:
            ancestors.append(node)
            node = node.parent
        return ancestors

    def _inactive(self, leaf: NodeState) -> bool:
        """Whether the leaf is on a branch made inactive (one a door traversal did not choose)."""
        node: NodeState | None = leaf
        while node is not None:
            if not node.is_active:
                return True
            node = node.parent
        return False

    def _start_next(self, context: ExecutionContext) -> bool:
        """Start the next group if it may start now; return whether something started."""
        index = self._entry_index(self.next_index, context)
        if index != self.next_index:
            self._set_next_index(index)
        if context.stop_automatic_execution:
            context.stop_automatic_execution = False
            self.control.automatic_execution = False
            return False
        if index >= len(self.leaves):
            return False
        manual = not self.control.automatic_execution
        if manual and not self.control.manual_step.pending:
            return False
        group = self._group(index)[:1] if manual else self._group(index)
        if not self.control.concurrency_enabled and self.executing:
            return False
        if any(self.leaves[member].id in self.executing for member in group) or any(
            (waited := self._waited_active(member)) is not None
            and self.leaves[waited].id in self.executing
            for member in group
        ):
            return False
        # vetoed only when it would start now, not while it waits for the leaf before it
        reason = self._veto(index, context)
        if reason is not None:
            leaf = self.leaves[index]
            leaf.log("ERROR", reason, context.now_s)
            leaf.has_failed = True
            # a refused start is the leaf's failure, reported like one that ran
            self.events.append(("failed", leaf))
            self.control.automatic_execution = False
            return False
        if manual:
            self.control.manual_step.take()
        self._set_next_index(group[-1] + 1)
        for member in group:
            for span in self._spans_from.get(member, ()):
                span.state.phase = "TRYING"
                self._try_failed.discard(span.state.id)
        for member in group:
            leaf = self.leaves[member]
            executor = self.executors[leaf.id]
            assert isinstance(executor, ActionExecutor)
            leaf.has_failed = False
            leaf.is_executing = True
            self.executing.add(leaf.id)
            self.events.append(("started", leaf))
            context.jump_to = None
            if context.preview:
                started = self._guarded(executor, lambda: _preview(executor, context))
            else:
                started = self._guarded(executor, lambda: executor.start(context))
            if started is None:
                self._complete(leaf, ActionOutcome.FAILED)
                continue
            if context.jump_to is not None and context.jump_to != NEXT:
                if not self._jump(leaf, context.jump_to):
                    self._complete(leaf, ActionOutcome.FAILED)
                    continue
                self._stop_all_but(
                    leaf, context, f"skipped: '{leaf.name}' went to '{context.jump_to}'"
                )
            if context.preview:
                self._complete(leaf, ActionOutcome.SUCCEEDED)
            else:
                self._step(executor, context)
        return True

    def _jump(self, goto: ActionNodeState, target_name: str) -> bool:
        target = resolve_goto(self.tree.root.definition, target_name)
        state = next((node for node in self.tree if node.definition is target), None)
        if state is None:
            goto.log("ERROR", f"no node named '{target_name}' to go to", self._now_s)
            return False
        self._set_next_index(self._first_leaf_at_or_after(state))
        return True

    def _take_goto_request(self, target: NodeState, context: ExecutionContext) -> None:
        """An external request (AI2R) to run from ``target``: the index goes to its first leaf.

        Like a goto it moves the index and stops the leaves executing; unlike one it also
        clears failure flags and turns automatic execution on, since the requester asks for a
        run, not only a position.
        """
        if target.id not in self.tree:
            LOG.warning("ignored a request to go to '%s': it is not in the tree", target.name)
            return
        self._stop_all_but(None, context, f"skipped: a request went to '{target.name}'")
        for leaf in self.leaves:
            leaf.has_failed = False
        self._try_failed.clear()
        self._set_next_index(self._first_leaf_at_or_after(target))
        if not self.control.automatic_execution:
            self.control.automatic_execution = True

    def _take_stop_request(self, context: ExecutionContext) -> None:
        """The operator's stop: every executing leaf stops and execution pauses.

        Automatic execution is written off even when it already is, so that the robot's newer
        record of it shows every replica that the request was taken.
        """
        order = sorted(self._index_of[leaf_id] for leaf_id in self.executing)
        stopped = [self.leaves[index] for index in order]
        self._stop_all_but(None, context, OPERATOR_STOP_REASON)
        self.control.automatic_execution = False
        root = self.tree.root
        if not stopped:
            root.log("INFO", "the operator stopped execution: nothing was executing", context.now_s)
            return
        self._set_next_index(self._index_of[stopped[0].id])
        names = ", ".join(f"'{leaf.name}'" for leaf in stopped)
        root.log(
            "WARN",
            f"the operator stopped execution: stopped {names}; next is '{stopped[0].name}'",
            context.now_s,
        )
        LOG.info("the operator stopped execution: stopped %s", names)

    def _survivor(self, node_id: int, alive: set[int]) -> NodeState | None:
        """The nearest ancestor of a (deleted) node that is still in the tree."""
        while node_id in self._parent_ids:
            node_id = self._parent_ids[node_id]
            if node_id in alive:
                return self.tree.node(node_id)
        return None

    def _stop_all_but(
        self, keep: ActionNodeState | None, context: ExecutionContext, reason: str
    ) -> None:
        for leaf_id in sorted(self.executing, key=self._index_of.__getitem__):
            executor = self.executors[leaf_id]
            if executor.state is not keep:
                assert isinstance(executor, ActionExecutor)
                self._stop(executor, context, reason, executor.state.parent)

    def _stop(
        self,
        executor: ActionExecutor[Any],
        context: ExecutionContext,
        reason: str,
        ancestor: NodeState | None,
    ) -> None:
        """Interrupts a running leaf: it cancels what it commanded; the logs say why."""
        leaf = executor.state
        self._guarded(executor, lambda: executor.stop(context, reason))
        self.executing.discard(leaf.id)
        leaf.is_executing = False
        self.events.append(("stopped", leaf))
        LOG.info("stopped '%s': %s", leaf.name, reason)
        if ancestor is not None:
            ancestor.log("WARN", f"stopped '{leaf.name}': {reason}", context.now_s)

    def _step(self, executor: ActionExecutor[Any], context: ExecutionContext) -> None:
        outcome = self._guarded(executor, lambda: executor.step(context))
        if not isinstance(outcome, ActionOutcome):
            outcome = ActionOutcome.FAILED
        if outcome is not ActionOutcome.RUNNING:
            self._complete(executor.state, outcome)

    def _complete(self, leaf: ActionNodeState, outcome: ActionOutcome) -> None:
        self.events.append((outcome.value, leaf))
        self.executing.discard(leaf.id)
        leaf.is_executing = False
        index = self._index_of[leaf.id]
        spans = self._spans_of[index]
        if outcome is ActionOutcome.FAILED:
            leaf.has_failed = True
            for span in reversed(spans):  # the innermost fallback catches
                if span.state.phase == "TRYING":
                    self._try_failed.add(span.state.id)
                    span.state.phase = "CATCHING"
                    self._set_next_index(span.try_end + 1)
                    return
            self.control.automatic_execution = False
            self._set_next_index(index)
            return
        for span in spans:
            tried = range(span.first, span.try_end + 1)
            # the try succeeded once none of its leaves is left to start or still running
            if (
                span.state.phase == "TRYING"
                and span.state.id not in self._try_failed
                and not span.first <= self.next_index <= span.try_end
                and not any(self.leaves[i].id in self.executing for i in tried)
            ):
                span.state.phase = "SUCCEEDED"
                if span.try_end < self.next_index <= span.last + 1:
                    self._set_next_index(span.last + 1)  # skip the catch

    def _guarded(self, executor: NodeExecutor[Any], call: object) -> object:
        """Run an executor method; an exception fails the node, logged, and returns None."""
        try:
            result = call()  # type: ignore[operator]
            return True if result is None else result
        except Exception as error:  # an executor's bug or bad input fails its node, not us
            self._fail(executor, error)
            return None

    def _fail(self, executor: NodeExecutor[Any], error: Exception) -> None:
        """An executor method raised: its node fails, with the message in the node's log."""
        LOG.warning("'%s' failed: %s: %s", executor.state.name, type(error).__name__, error)
        executor.state.log("ERROR", f"{type(error).__name__}: {error}", self._now_s)
        if isinstance(executor.state, ActionNodeState):
            executor.state.has_failed = True


def _preview(executor: ActionExecutor[Any], context: ExecutionContext) -> None:
    executor.start_s = context.now_s
    executor.trigger(context)
