"""The base of every node type's inspector widget: header, fields, status, log, notes."""

from __future__ import annotations

from typing import Any, ClassVar

import dearpygui.dearpygui as dpg
from operator_ui.app.app_context import AppContext
from operator_ui.twin.frame_references import FrameReference, frame_name_fields
from operator_ui.twin.twin_overlay import TwinOverlay
from operator_ui.widgets.field_editor import FieldEditor

from behaviors.frames.reference_frame_tree import ReferenceFrameTree
from behaviors.nodes.base.node_state import NodeState

STATUS_COLOR = (150, 200, 255)
GOOD_COLOR = (110, 220, 110)
BAD_COLOR = (255, 100, 100)


class NodeWidget:
    """Draws one node in the inspector and edits it through the replica.

    Layout as in IHMC's RDX node settings: type and index, the definition's fields (the
    shared field editor, driven by the definition's specs; ``executeAfterAction`` first for
    leaves), the type's own additions (``build_extras`` / ``refresh_extras``), the robot-owned
    status, the node's log, then the notes. Subclasses set ``json_type`` and add only what
    their type needs, in the inspector and, where the node has geometry, in the 3D twin
    (``twin_overlay``, and ``referenced_frames``: the frames drawn while it is selected).

    Args:
        ui: the app context.
        parent: the container to build in.
        state: the node shown.
    """

    json_type: ClassVar[str] = ""

    def __init__(self, ui: AppContext, parent: int | str, state: NodeState) -> None:
        self.ui = ui
        self.node_id = state.id
        definition = state.definition
        specs = [spec for spec in definition.specs if spec.json_name != "notes"]
        specs.sort(key=lambda spec: spec.json_name != "executeAfterAction")
        dpg.add_text(self._header(state), parent=parent, tag=self._tag("header"))
        dpg.add_separator(parent=parent)
        self.fields = FieldEditor(ui, parent, state.id, definition, tuple(specs))
        self._extras = dpg.add_group(parent=parent)
        self.build_extras(self._extras, state)
        dpg.add_separator(parent=parent)
        dpg.add_text("Status (written by the robot)", parent=parent)
        self._status: dict[str, int | str] = {}
        for spec in state.specs:
            if spec.json_name == "recentLogMessages":
                continue
            self._status[spec.json_name] = dpg.add_text(
                "", parent=parent, color=STATUS_COLOR, wrap=420
            )
        dpg.add_text("Log", parent=parent)
        self._log = dpg.add_text("", parent=parent, wrap=420)
        dpg.add_separator(parent=parent)
        notes = tuple(spec for spec in definition.specs if spec.json_name == "notes")
        self.notes = FieldEditor(ui, parent, state.id, definition, notes)

    def _tag(self, part: str) -> str:
        return f"inspector-{self.node_id}-{part}"

    def _header(self, state: NodeState) -> str:
        tree = self.ui.client.replica.tree
        where = ""
        if tree is not None and state.definition.is_leaf:
            leaves = tree.leaves()
            where = f"  leaf {leaves.index(state)} of {len(leaves)}" if state in leaves else ""
        return f"{state.definition.json_type}  id {state.id:x}{where}"

    @classmethod
    def twin_overlay(cls, state: NodeState, frames: ReferenceFrameTree) -> TwinOverlay | None:
        """What the node draws in the 3D twin, its poses resolved in ``frames`` (nothing here).

        Raises:
            StackError: a frame does not resolve (the message names it and the known ones).
            ValueError: the definition cannot be drawn (the message says why).
        """
        return None

    @classmethod
    def referenced_frames(
        cls, state: NodeState, frames: ReferenceFrameTree
    ) -> tuple[FrameReference, ...]:
        """The frames the node's parameters name, which the twin draws while it is selected.

        By default every frame-name parameter that names one; a type whose mode leaves a
        frame unused, or that names frames otherwise, says so. ``frames`` is the live tree
        (for frames under a named object); a name it lacks is returned all the same.
        """
        return frame_name_fields(state.definition)

    def build_extras(self, parent: int | str, state: NodeState) -> None:
        """Add the type's own items (nothing by default)."""

    def refresh_extras(self, state: NodeState) -> None:
        """Update the type's own items each frame (nothing by default)."""

    def refresh(self, state: NodeState) -> None:
        """Show the node as the replica has it now."""
        dpg.set_value(self._tag("header"), self._header(state))
        self.fields.refresh(state.definition)
        self.notes.refresh(state.definition)
        values = state.values()
        for name, item in self._status.items():
            spec = state.spec(name)
            dpg.set_value(item, f"{name}: {spec.value_type.to_json(values[name])}")
        log = values.get("recentLogMessages", ())
        dpg.set_value(
            self._log,
            "\n".join(
                f"{entry['timeS']:.2f} s {entry['level']}: {entry['message']}" for entry in log[-8:]
            )
            or "(empty)",
        )
        self.refresh_extras(state)

    def state(self) -> dict[str, Any]:
        """What the inspector shows, for ``state.json``."""
        return {
            "header": dpg.get_value(self._tag("header")),
            "fields": {**self.fields.state(), **self.notes.state()},
            "status": {name: dpg.get_value(item) for name, item in self._status.items()},
            "log": dpg.get_value(self._log),
            "extras": self.extras_state(),
        }

    def extras_state(self) -> dict[str, Any]:
        """The type's own items as shown (texts of its extras group)."""
        return {
            str(dpg.get_item_alias(item) or item): dpg.get_value(item)
            for item in dpg.get_item_children(self._extras, 1) or []
            if dpg.get_item_type(item) == "mvAppItemType::mvText"
        }
