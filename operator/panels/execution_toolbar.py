"""The execution toolbar: automatic on/off, step, stop, set next, failure reset, the toggles."""

from __future__ import annotations

from typing import Any

import dearpygui.dearpygui as dpg
from operator_ui.app import window_tags
from operator_ui.editing.pending_edits import FieldKey
from operator_ui.panels.panel import Panel

from behaviors.cli.outline import short_type

TOGGLES = (
    ("automaticExecution", "Autonomously"),
    ("concurrencyEnabled", "Concurrency"),
    ("previewMode", "Preview (kinematic)"),
)


class ExecutionToolbar(Panel):
    """Every control mirrors the robot's current value (the replica's), not the last click."""

    tag = window_tags.EXECUTION
    title = "Execution"

    def build_content(self) -> None:
        with dpg.group(horizontal=True):
            dpg.add_button(label="<", tag="exec-previous", callback=lambda: self._step_index(-1))
            dpg.add_text("next -", tag="exec-index")
            dpg.add_button(label=">", tag="exec-following", callback=lambda: self._step_index(1))
            for name, label in TOGGLES[:1]:
                dpg.add_checkbox(
                    label=label, tag=f"exec-{name}", user_data=name, callback=self._toggle
                )
            dpg.add_button(label="Manually", tag="exec-step", callback=self._manual_step)
            dpg.add_button(label="Reset failures", callback=self._reset_failures)
        with dpg.group(horizontal=True):
            dpg.add_button(label="Stop", tag="exec-stop", callback=self._stop)
            with dpg.tooltip("exec-stop"):
                dpg.add_text(
                    "stop every executing leaf (a walk after its current step, a hand where it "
                    "is) and pause on the first one stopped"
                )
            for name, label in TOGGLES[1:]:
                dpg.add_checkbox(
                    label=label, tag=f"exec-{name}", user_data=name, callback=self._toggle
                )
            dpg.add_button(label="Set next here", callback=self._set_next_here)
        dpg.add_text("", tag="exec-executing")
        dpg.add_text("", tag="exec-pending", color=(250, 200, 70))

    def draw(self) -> None:
        replica = self.ui.client.replica
        control = replica.control.values()
        tree = replica.tree
        leaves = tree.leaves() if tree is not None else []
        index = control["nextExecutionIndex"]
        next_name = leaves[index].name if index < len(leaves) else "end"
        dpg.set_value("exec-index", f"next {index} of {len(leaves)}: {next_name}")
        for name, _label in TOGGLES:
            if dpg.get_value(f"exec-{name}") != control[name]:
                dpg.set_value(f"exec-{name}", control[name])
        dpg.configure_item("exec-step", enabled=not control["automaticExecution"])
        executing = [state for state in leaves if getattr(state, "is_executing", False)]
        dpg.set_value(
            "exec-executing",
            "Executing: "
            + (
                ", ".join(f"{state.name} ({short_type(state.definition)})" for state in executing)
                or "nothing"
            ),
        )
        pending = [name for name in control if self.ui.pending.is_pending(FieldKey(0, name))]
        lost = [
            f"{key.json_name} (won by {self.ui.writer_name(edit.writer_id)})"
            for key, edit in self.ui.pending.lost.items()
            if key.node_id == 0
        ]
        dpg.set_value(
            "exec-pending",
            ("pending: " + ", ".join(pending) if pending else "")
            + ("  lost: " + ", ".join(lost) if lost else ""),
        )

    def state(self) -> dict[str, Any]:
        return {
            "index": dpg.get_value("exec-index"),
            "executing": dpg.get_value("exec-executing"),
            "pending": dpg.get_value("exec-pending"),
            "manual_step_enabled": dpg.get_item_configuration("exec-step")["enabled"],
            **{name: dpg.get_value(f"exec-{name}") for name, _label in TOGGLES},
        }

    def _toggle(self, sender: int | str, value: bool, name: str) -> None:
        self.ui.act(lambda: self.ui.write_field(0, name, value))

    def _step_index(self, step: int) -> None:
        replica = self.ui.client.replica
        size = len(replica.tree.leaves()) if replica.tree is not None else 0
        index = max(0, min(size, replica.control.next_execution_index + step))
        self.ui.act(lambda: self.ui.write_field(0, "nextExecutionIndex", index))

    def _manual_step(self) -> None:
        self.ui.act(self.ui.client.replica.request_manual_step, "manual step requested")

    def _stop(self) -> None:
        self.ui.act(self.ui.client.replica.request_stop, "stop requested")

    def _reset_failures(self) -> None:
        self.ui.act(self.ui.client.replica.request_failure_reset, "failure reset requested")

    def _set_next_here(self) -> None:
        tree = self.ui.client.replica.tree
        state = self.ui.selected()
        if tree is None or state is None or not state.definition.is_leaf:
            self.ui.view.say("select a leaf to make it next", is_error=True)
            return
        index = tree.leaves().index(state)
        self.ui.act(lambda: self.ui.write_field(0, "nextExecutionIndex", index))
