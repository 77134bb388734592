"""One process of a launch set: its command, when it may start, and when it counts as up."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class ProcessSpec:
    """How to run one process of a set.

    Attributes:
        name: the name the launcher prints (``sim``, ``controller``, ...).
        argv: the command line.
        ready_banner: text in its output that says it listens; None: ready once started.
        after: names of processes that must be ready before this one starts (the lockstep sim
            starts after the controller and estimator listen, so no tick goes unanswered).
        stop_last: stopped after every other process (the recorder, so it logs the shutdown).
    """

    name: str
    argv: tuple[str, ...]
    ready_banner: str | None = None
    after: tuple[str, ...] = field(default_factory=tuple)
    stop_last: bool = False
