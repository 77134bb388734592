"""Wait: a pause in robot time, for settling and for spacing controller requests."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.action_node_definition import ActionNodeDefinition
from behaviors.nodes.base.common_values import DURATION


class WaitActionDefinition(ActionNodeDefinition):
    """Wait: a pause in robot time, for settling and for spacing controller requests."""

    json_type = "WaitActionDefinition"
    wire_type_byte = 19
    stem = "wait_action"

    wait_duration = FieldSpec("waitDuration", DURATION, 1.0, "how long to wait, in robot time [s]")
