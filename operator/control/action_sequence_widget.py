"""Inspector widget of ActionSequence: its leaves and which of them are executing."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.widgets.node_widget import NodeWidget

from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.control.action_sequence_definition import ActionSequenceDefinition


def leaf_summary(state: NodeState) -> str:
    """How many leaves a node holds, and which are executing or failed."""
    leaves = [node for node in state.walk() if isinstance(node, ActionNodeState)]
    executing = [node.name for node in leaves if node.is_executing]
    failed = [node.name for node in leaves if node.has_failed]
    return (
        f"{len(leaves)} leaves; executing: {', '.join(executing) or 'none'}; "
        f"failed: {', '.join(failed) or 'none'}"
    )


class ActionSequenceWidget(NodeWidget):
    """A passive grouping: shows its leaves' progress."""

    json_type = ActionSequenceDefinition.json_type

    def build_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("leaves"), wrap=420)

    def refresh_extras(self, state: NodeState) -> None:
        dpg.set_value(self._tag("leaves"), leaf_summary(state))
