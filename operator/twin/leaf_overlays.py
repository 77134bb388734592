"""The twin's overlays of nodes from each type's widget: ``twin_overlay``, ``referenced_frames``."""

from __future__ import annotations

from collections.abc import Iterable

from operator_ui.twin.frame_references import ResolvedFrame, resolve_references
from operator_ui.twin.twin_overlay import TwinOverlay
from operator_ui.widgets.widget_table import widget_for

from behaviors.errors import StackError
from behaviors.frames.reference_frame_tree import ReferenceFrameTree
from behaviors.nodes.base.node_state import NodeState


def leaf_overlays(leaves: Iterable[NodeState], frames: ReferenceFrameTree) -> list[TwinOverlay]:
    """The overlays of these leaves (the selected and the executing ones), in order.

    Each node type's widget says what its leaf draws (``NodeWidget.twin_overlay``: a walk its
    footsteps, an arm in HAND_POSE its palm goal; most types nothing). A pose that does not
    resolve, or a definition its planner refuses, gives a problem that names the leaf and
    the reason (an unknown frame lists the known ones), never an exception.
    """
    overlays = []
    for state in leaves:
        try:
            overlay = widget_for(state.definition.json_type).twin_overlay(state, frames)
        except (StackError, ValueError) as error:
            overlay = TwinOverlay((), "", f"{state.name}: {error}")
        if overlay is not None:
            overlays.append(overlay)
    return overlays


def node_frames(state: NodeState, frames: ReferenceFrameTree) -> list[ResolvedFrame]:
    """The frames a node refers to (its type's ``referenced_frames``), resolved in ``frames``.

    One that does not resolve comes back without a pose and with the reason; nothing raises.
    """
    references = widget_for(state.definition.json_type).referenced_frames(state, frames)
    return resolve_references(references, frames)
