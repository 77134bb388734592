"""One moment worth stepping to on the timeline: an edit, a leaf start, a failure."""

from __future__ import annotations

import enum
from typing import NamedTuple


class EventKind(enum.Enum):
    """What happened."""

    EDIT = "edit"  # a definition field, a node's place, the tree, or an execution field changed
    LEAF_START = "leaf start"  # a leaf began executing
    FAILURE = "failure"  # a leaf failed


class TimelineEvent(NamedTuple):
    """A moment of the log.

    Attributes:
        time_s: from the log's first event [s].
        kind: what happened.
        node_id: the node it happened to; 0 for the root's execution fields and a new tree.
        description: for a person, e.g. ``/Approach door/Head up: pitchInDegrees by 7f3a...``.
    """

    time_s: float
    kind: EventKind
    node_id: int
    description: str
