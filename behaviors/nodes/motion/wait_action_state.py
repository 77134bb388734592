"""Runtime state of the WaitAction node type."""

from __future__ import annotations

from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition


class WaitActionState(ActionNodeState[WaitActionDefinition]):
    """Runtime state of a wait: elapsed and nominal times, written by the robot."""

    definition_type = WaitActionDefinition
