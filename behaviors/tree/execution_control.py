"""The root's execution fields, which either side may set, and its one-shot requests."""

from __future__ import annotations

from behaviors.fields.field_holder import FieldHolder
from behaviors.fields.field_spec import FieldSpec
from behaviors.fields.notification import Notification
from behaviors.values.scalar_types import Boolean, Integer


class ExecutionControl(FieldHolder):
    """How the tree executes: bidirectional fields plus notifications applied once on the robot.

    Attributes:
        manual_step: request to start the next leaf while automatic execution is off.
        failure_reset: request to clear every failure flag.
        stop: request to stop every executing leaf and pause: each gets ``stop``, automatic
            execution turns off and the next index goes back to the first leaf stopped.
    """

    automatic_execution = FieldSpec(
        "automaticExecution", Boolean(), False, "run groups of leaves until the end or a failure"
    )
    next_execution_index = FieldSpec(
        "nextExecutionIndex", Integer(minimum=0), 0, "depth-first index of the next leaf to execute"
    )
    concurrency_enabled = FieldSpec(
        "concurrencyEnabled",
        Boolean(),
        True,
        "start leaves whose executeAfterAction allows it together",
    )
    preview_mode = FieldSpec(
        "previewMode",
        Boolean(),
        False,
        "actions show what they would do without commanding the robot",
    )

    def __init__(self, *args: object, **kwargs: object) -> None:
        super().__init__(*args, **kwargs)  # type: ignore[arg-type]
        self.manual_step = Notification()
        self.failure_reset = Notification()
        self.stop = Notification()
