"""The shared field editor: one input per FieldSpec, pending until the robot confirms."""

from __future__ import annotations

from typing import Any

import dearpygui.dearpygui as dpg
from operator_ui.app.app_context import AppContext
from operator_ui.editing.pending_edits import FieldKey
from operator_ui.widgets.field_forms import form_of, label_of, parse, shown

from behaviors.fields.field_holder import FieldHolder
from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.action_node_definition import BEGINNING, PREVIOUS
from behaviors.tree.node_references import NEXT
from behaviors.values.value_error import InvalidValueError

PENDING_COLOR = (250, 200, 70)
LOST_COLOR = (255, 120, 90)
ERROR_COLOR = (255, 90, 90)
INPUT_WIDTH = 200


class FieldEditor:
    """Inputs for the fields of one holder (a node's definition, or the root's execution).

    Each input shows the replica's current value (refreshed every frame unless the operator is
    typing in it); entering a value parses and range-checks it first, and a bad one is shown in
    red and never sent. A sent edit is marked *pending* until the robot's replica shows it;
    if a concurrent edit won, the field shows the winner and who wrote it.

    Args:
        ui: the app context.
        parent: the Dear PyGui container to build in.
        node_id: the node (0 for the root's execution fields).
        holder: reads the current holder (definition or execution control).
        specs: the fields to edit, in order.
    """

    def __init__(
        self,
        ui: AppContext,
        parent: int | str,
        node_id: int,
        holder: FieldHolder,
        specs: tuple[FieldSpec, ...],
    ) -> None:
        self.ui = ui
        self.node_id = node_id
        self.holder = holder
        self.specs = specs
        self._inputs: dict[str, int | str] = {}
        self._notes: dict[str, int | str] = {}
        self._tooltips: dict[str, int | str] = {}
        self._errors: dict[str, str] = {}
        self._shown: dict[str, Any] = {}
        for spec in specs:
            self._build(parent, spec)

    def _build(self, parent: int | str, spec: FieldSpec) -> None:
        form = form_of(spec)
        value = shown(spec, self.holder.values()[spec.json_name])
        label = label_of(spec)
        with dpg.group(parent=parent):
            if form == "boolean":
                item = dpg.add_checkbox(label=label, default_value=value, callback=self._entered)
            elif form == "number":
                decimals = getattr(spec.value_type, "decimals", 3)
                item = dpg.add_input_double(
                    label=label,
                    default_value=value,
                    format=f"%.{decimals}f",
                    width=INPUT_WIDTH,
                    on_enter=True,
                    step=0,
                    callback=self._entered,
                )
            elif form == "integer":
                item = dpg.add_input_int(
                    label=label,
                    default_value=value,
                    width=INPUT_WIDTH,
                    on_enter=True,
                    step=0,
                    callback=self._entered,
                )
            elif form == "choice":
                item = dpg.add_combo(
                    list(spec.value_type.options),  # type: ignore[attr-defined]
                    label=label,
                    default_value=value,
                    width=INPUT_WIDTH,
                    callback=self._entered,
                )
            elif form in ("frame", "node"):
                item = dpg.add_combo(
                    self._choices(spec),
                    label=label,
                    default_value=value,
                    width=INPUT_WIDTH,
                    callback=self._entered,
                )
            else:
                item = dpg.add_input_text(
                    label=label,
                    default_value=value,
                    width=INPUT_WIDTH + (150 if form == "json" else 0),
                    on_enter=True,
                    multiline=spec.json_name == "notes",
                    height=60 if spec.json_name == "notes" else 0,
                    callback=self._entered,
                )
            dpg.set_item_user_data(item, spec)
            self._notes[spec.json_name] = dpg.add_text("", show=False, wrap=400)
            with dpg.tooltip(item):
                dpg.add_text(spec.doc or spec.json_name, wrap=360)
                self._tooltips[spec.json_name] = dpg.add_text("", wrap=360)
        self._inputs[spec.json_name] = item
        self._shown[spec.json_name] = value

    def _choices(self, spec: FieldSpec) -> list[str]:
        if form_of(spec) == "frame":
            return self.ui.frame_names()
        tree = self.ui.client.replica.tree
        names = [str(state.name) for state in tree] if tree is not None else []
        fixed = [PREVIOUS, BEGINNING] if spec.json_name == "executeAfterAction" else [NEXT]
        return fixed + [name for name in names if name not in fixed]

    def _entered(self, sender: int | str, app_data: Any, spec: FieldSpec) -> None:
        try:
            value = parse(spec, app_data)
        except InvalidValueError as error:
            self._errors[spec.json_name] = str(error)
            return
        self._errors.pop(spec.json_name, None)
        self.ui.act(lambda: self.ui.write_field(self.node_id, spec.json_name, value))

    def refresh(self, holder: FieldHolder) -> None:
        """Show the replica's values and each field's pending, lost or refused state."""
        self.holder = holder
        values = holder.values()
        for spec in self.specs:
            name = spec.json_name
            item = self._inputs[name]
            value = shown(spec, values[name])
            if value != self._shown[name] and not dpg.is_item_active(item):
                dpg.set_value(item, value)
                self._shown[name] = value
            if form_of(spec) in ("frame", "node") and dpg.is_item_hovered(item):
                dpg.configure_item(item, items=self._choices(spec))
            key = FieldKey(self.node_id, name)
            note, color = self._note(key)
            note_item = self._notes[name]
            if dpg.get_value(note_item) != note:
                dpg.set_value(note_item, note)
                dpg.configure_item(note_item, show=bool(note), color=color)
            writer = self.ui.writer_name(holder.modified(name).writer_id)
            dpg.set_value(self._tooltips[name], f"last written by {writer}")

    def _note(self, key: FieldKey) -> tuple[str, tuple[int, int, int]]:
        error = self._errors.get(key.json_name)
        if error:
            return f"  refused, not sent: {error}", ERROR_COLOR
        if self.ui.pending.is_pending(key):
            return "  pending: the robot has not shown this edit yet", PENDING_COLOR
        lost = self.ui.pending.lost.get(key)
        if lost is not None:
            return (
                f"  a concurrent edit by {self.ui.writer_name(lost.writer_id)} won",
                LOST_COLOR,
            )
        return "", PENDING_COLOR

    def state(self) -> dict[str, Any]:
        """Each field as shown: value, note (pending, lost, refused) and last writer."""
        fields = {}
        for spec in self.specs:
            name = spec.json_name
            key = FieldKey(self.node_id, name)
            fields[name] = {
                "value": dpg.get_value(self._inputs[name]),
                "note": dpg.get_value(self._notes[name]).strip(),
                "pending": self.ui.pending.is_pending(key),
                "writer": self.ui.writer_name(self.holder.modified(name).writer_id),
            }
        return fields
