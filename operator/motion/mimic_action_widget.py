"""Inspector widget of Mimic: a picker of the library's recordings, and the replay's progress."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.widgets.action_node_widget import ActionNodeWidget

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.motion.mimic_action_definition import MimicActionDefinition
from behaviors.nodes.motion.mimic_action_state import MimicActionState

RECORDINGS = "recordings"
"""The library folder ``bin/mimic-record`` writes to by convention."""


class MimicActionWidget(ActionNodeWidget):
    """Replays a recorded whole-body trajectory."""

    json_type = MimicActionDefinition.json_type

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_combo(
            self._recordings(),
            label="pick a recording",
            parent=parent,
            tag=self._tag("recordings"),
            width=260,
            callback=self._picked,
        )
        dpg.add_text("", parent=parent, tag=self._tag("replay"))

    def _recordings(self) -> list[str]:
        folder = self.ui.library.root / RECORDINGS
        if not folder.is_dir():
            return []
        return sorted(
            path.relative_to(self.ui.library.root).as_posix() for path in folder.rglob("*.json")
        )

    def _picked(self, sender: int | str, name: str) -> None:
        self.ui.act(lambda: self.ui.write_field(self.node_id, "trajectoryFile", name))

    def refresh_leaf_extras(self, state: NodeState) -> None:
        assert isinstance(state, MimicActionState)
        if dpg.is_item_hovered(self._tag("recordings")):
            dpg.configure_item(self._tag("recordings"), items=self._recordings())
        dpg.set_value(
            self._tag("replay"),
            f"replays {state.definition.values()['trajectoryFile'] or '(no file)'}: "
            f"{state.replay_fraction * 100:.0f}% played",
        )
