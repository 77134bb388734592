"""What one replication schedule found."""

from __future__ import annotations

from typing import NamedTuple


class ScheduleResult(NamedTuple):
    """The verdict of one seeded schedule.

    Attributes:
        seed: the schedule's seed (it replays exactly).
        converged: every live replica ended with the robot's tree, execution and status, nothing
            was rejected or left waiting, the one-shot requests were applied at most once each,
            and the tree stayed a tree on every replica on every tick.
        ticks_to_converge: quiet ticks until the replicas agreed with every delivery sent before
            their first agreement arrived; None if they never did.
        lost_edits: field writes that a live replica still held when they were lost (the field
            ends older than the write, or with the same record and another value).
        writes_checked: writes whose node survived, checked against the robot's final tree.
        problems: what went wrong, first problem first; empty when all is well.
        loss: the schedule's loss probability.
        duplication: the schedule's duplication probability.
        sent: publications.
        actions: action kind -> count, e.g. ``{"field": 112, "restart": 1}``.
        recent_actions: the last actions before the verdict, for replaying a failure.
    """

    seed: int
    converged: bool
    ticks_to_converge: int | None
    lost_edits: int
    writes_checked: int
    problems: tuple[str, ...]
    loss: float
    duplication: float
    sent: int
    actions: dict[str, int]
    recent_actions: tuple[str, ...]

    @property
    def ok(self) -> bool:
        """Converged with no edit lost."""
        return self.converged and self.lost_edits == 0 and not self.problems
