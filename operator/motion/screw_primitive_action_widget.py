"""Inspector widget of ScrewPrimitive: the axis frame as the scene has it; its twin screw path."""

from __future__ import annotations

import math

import dearpygui.dearpygui as dpg
from operator_ui.twin.twin_overlay import (
    SCREW_RGB,
    Z_ONTO_AXIS,
    TwinOverlay,
    arrow_marker,
    goal_in_world,
    leaf_alpha,
    palm_markers,
)
from operator_ui.twin.twin_pose import Marker
from operator_ui.widgets.action_node_widget import ActionNodeWidget
from operator_ui.widgets.scene_object_summary import scene_object_summary

from behaviors.frames.reference_frame_tree import ReferenceFrameTree
from behaviors.frames.screw_motion import screw_motion
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.motion.screw_primitive_action_definition import (
    ScrewPrimitiveActionDefinition,
)

PALM_FRAMES = {"LEFT": "LeftPalm", "RIGHT": "RightPalm"}
PATH_POINTS = 12
"""Points drawn along the palm's path, the last one the palm goal."""
PATH_DOT_M = (0.015, 0.0, 0.0)
AXIS_DRAWN_M = 0.25
"""The screw axis is drawn at least this long, or as long as the travel along it [m]."""


class ScrewPrimitiveActionWidget(ActionNodeWidget):
    """Hand motion along a screw axis in an object's frame: shows that object live.

    In the twin, the screw axis (an orange arrow along the x axis of ``screwAxisPose`` in
    ``objectFrameName``, resolved in the live frames) and the palm's path along it, from the
    palm now, by the executor's own screw motion (``screw_motion``), ending in the palm goal.
    While it executes, the palm is already part way: the rest of the path is drawn, from the
    palm now, for the fraction of the nominal duration left.
    """

    json_type = ScrewPrimitiveActionDefinition.json_type

    @classmethod
    def twin_overlay(cls, state: NodeState, frames: ReferenceFrameTree) -> TwinOverlay | None:
        assert isinstance(state, ActionNodeState)
        definition = state.definition
        side = str(definition.side)
        axis = goal_in_world(frames, definition.screw_axis_pose, definition.object_frame_name)
        palm = frames.pose_in_world(PALM_FRAMES[side])
        translation_m = float(definition.translation)
        rotation_rad = math.radians(float(definition.rotation_in_degrees))
        left = 1.0
        if state.is_executing and state.nominal_execution_duration > 0:
            done = state.elapsed_execution_time / state.nominal_execution_duration
            left = max(0.0, 1.0 - done)
        alpha = leaf_alpha(state.is_executing)
        axis_x = axis.rotation @ Z_ONTO_AXIS[0]
        markers: list[Marker] = [
            arrow_marker(
                axis.translation,
                axis_x,
                SCREW_RGB,
                alpha,
                f"{state.name} screw axis",
                max(AXIS_DRAWN_M, abs(translation_m)),
            )
        ]
        path = [
            screw_motion(axis, left * translation_m, left * rotation_rad, step / PATH_POINTS) * palm
            for step in range(1, PATH_POINTS + 1)
        ]
        for index, pose in enumerate(path[:-1], start=1):
            x, y, z = (float(value) for value in pose.translation)
            label = f"{state.name} path {index}"
            markers.append(Marker((x, y, z), (*SCREW_RGB, alpha), label, "sphere", PATH_DOT_M))
        markers.extend(palm_markers(path[-1], side, alpha, f"{state.name} palm goal"))
        turn = math.degrees(left * rotation_rad)
        note = (
            f"{state.name}: {side.lower()} palm {turn:.0f} deg about and "
            f"{left * translation_m:.2f} m along the axis in {definition.object_frame_name}"
            + (f" ({100 * left:.0f}% left)" if state.is_executing else "")
        )
        return TwinOverlay(tuple(markers), note)

    def build_leaf_extras(self, parent: int | str, state: NodeState) -> None:
        dpg.add_text("", parent=parent, tag=self._tag("object"), wrap=420)

    def refresh_leaf_extras(self, state: NodeState) -> None:
        values = state.definition.values()
        frame = values["objectFrameName"]
        motion = f"{values['translation']:.3f} m and {values['rotationInDegrees']:.1f} deg"
        where = scene_object_summary(self.ui.client.scene, frame) if frame else "no frame named"
        dpg.set_value(self._tag("object"), f"{motion} about the axis; {where}")
