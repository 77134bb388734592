"""Inspector widget of Walk: footsteps done of the plan, the goal's frame; its twin footsteps."""

from __future__ import annotations

import dearpygui.dearpygui as dpg
from operator_ui.twin.twin_overlay import (
    DONE_RGBA,
    EXECUTING_ALPHA,
    PREVIEW_ALPHA,
    SIDE_RGB,
    TwinOverlay,
    planar_sole,
    sole_marker,
)
from operator_ui.widgets.action_node_widget import ActionNodeWidget

from behaviors.frames.reference_frame_tree import ReferenceFrameTree
from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.motion.walk_action_definition import WalkActionDefinition
from behaviors.nodes.motion.walk_action_state import WalkActionState
from robot.command_api.walk_plan import plan_walk


class WalkActionWidget(ActionNodeWidget):
    """Manual footsteps or a planned route: shows how far along the plan the robot is.

    In the twin, an executing walk draws the steps the robot sent (its state's
    ``plannedFootsteps``, the done ones grey); any other walk a preview planned from the
    stance now by the executor's own planner (``plan_walk``), as the robot would on trigger.
    """

    json_type = WalkActionDefinition.json_type

    @classmethod
    def twin_overlay(cls, state: NodeState, frames: ReferenceFrameTree) -> TwinOverlay | None:
        assert isinstance(state, WalkActionState)
        if state.is_executing and state.planned_footsteps:
            done = int(state.completed_footsteps)
            markers = tuple(
                sole_marker(
                    planar_sole(step["x"], step["y"], step["z"], step["yawInDegrees"]),
                    DONE_RGBA if index < done else (*SIDE_RGB[str(step["side"])], EXECUTING_ALPHA),
                    f"{state.name} step {index + 1}",
                )
                for index, step in enumerate(state.planned_footsteps)
            )
            note = f"{state.name}: walking, step {done} of {state.total_footsteps} done"
            return TwinOverlay(markers, note)
        plan = plan_walk(state.definition, frames)
        markers = tuple(
            sole_marker(
                step.sole_in_world,
                (*SIDE_RGB[step.side], PREVIEW_ALPHA),
                f"{state.name} step {index + 1}",
            )
            for index, step in enumerate(plan.steps)
        )
        note = f"{state.name}: preview of {len(markers)} steps from the stance now"
        return TwinOverlay(markers, note)

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("footsteps"))

    def refresh_leaf_extras(self, state: NodeState) -> None:
        assert isinstance(state, WalkActionState)
        values = state.definition.values()
        route = (
            f"{len(values['footsteps'])} manual footsteps"
            if values["mode"] == "MANUAL_FOOTSTEPS"
            else f"to goal in {values['parentFrameName']} via {len(values['waypoints'])} waypoints"
        )
        dpg.set_value(
            self._tag("footsteps"),
            f"{route}; footsteps done {state.completed_footsteps} of {state.total_footsteps}",
        )
