"""The base of leaf widgets: progress with time remaining, and pose errors against tolerance."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.widgets.node_widget import BAD_COLOR, GOOD_COLOR, NodeWidget

from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.node_state import NodeState


class ActionNodeWidget(NodeWidget):
    """A leaf: its progress bar (elapsed against nominal duration) and, where the state tracks
    a pose, the position and orientation errors, green within the definition's tolerances."""

    def build_extras(self, parent: int | str, state: NodeState) -> None:
        self._progress = dpg.add_progress_bar(parent=parent, width=-1, overlay="not executing")
        self._tracking = dpg.add_text("", parent=parent, tag=self._tag("tracking"), show=False)
        self.build_leaf_extras(parent, state)

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        """The leaf type's own items (nothing by default)."""

    def refresh_leaf_extras(self, state: NodeState) -> None:
        """Update the leaf type's own items."""

    def refresh_extras(self, state: NodeState) -> None:
        assert isinstance(state, ActionNodeState)
        nominal, elapsed = state.nominal_execution_duration, state.elapsed_execution_time
        if state.is_executing and nominal > 0:
            dpg.set_value(self._progress, min(1.0, elapsed / nominal))
            dpg.configure_item(self._progress, overlay=f"{max(0.0, nominal - elapsed):.1f} s left")
        else:
            dpg.set_value(self._progress, 0.0)
            dpg.configure_item(
                self._progress, overlay="failed" if state.has_failed else "not executing"
            )
        values = state.values()
        if "positionError" in values:
            definition = state.definition.values()
            tolerance = definition.get("positionTolerance")
            angle_tolerance = definition.get("orientationToleranceInDegrees")
            within = (tolerance is None or values["positionError"] <= tolerance) and (
                angle_tolerance is None or values["orientationError"] <= angle_tolerance
            )
            limits = (
                f" (tolerance {tolerance:.3f} m, {angle_tolerance:.1f} deg)"
                if tolerance is not None and angle_tolerance is not None
                else ""
            )
            dpg.set_value(
                self._tracking,
                f"error {values['positionError']:.3f} m, {values['orientationError']:.1f} deg"
                + limits,
            )
            dpg.configure_item(self._tracking, show=True, color=GOOD_COLOR if within else BAD_COLOR)
        self.refresh_leaf_extras(state)
