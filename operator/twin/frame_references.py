"""The frames a node's parameters name, resolved in the live frame tree for the twin."""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any, NamedTuple

import pinocchio as pin
from operator_ui.twin.twin_overlay import frame_axes
from operator_ui.twin.twin_pose import Marker

from behaviors.errors import StackError
from behaviors.frames.reference_frame_tree import ReferenceFrameTree
from behaviors.nodes.base.common_values import FRAME_NAME
from behaviors.nodes.base.node_definition import NodeDefinition

REFERENCE_ALPHA = 0.8


class FrameReference(NamedTuple):
    """A frame a node refers to, and the parameter that names it.

    Attributes:
        field: the parameter, e.g. ``palmParentFrameName`` (``sceneObjectDefinition.frameNameA``
            inside a record; ``doorFrameObjectName/DoorPanel`` for a frame under a named one).
        frame_name: the frame.
    """

    field: str
    frame_name: str


class ResolvedFrame(NamedTuple):
    """A reference looked up in the live frames.

    Attributes:
        reference: what the node names.
        pose_in_world: the frame's pose now, or None when it does not resolve.
        problem: why it does not resolve (the known frames listed), else "".
    """

    reference: FrameReference
    pose_in_world: pin.SE3 | None
    problem: str = ""

    def state(self) -> dict[str, Any]:
        """For ``state.json``: the field, the frame, whether it resolved, where, or why not."""
        position = None
        if self.pose_in_world is not None:
            position = [float(value) for value in self.pose_in_world.translation]
        return {
            "field": self.reference.field,
            "frame": self.reference.frame_name,
            "resolved": self.pose_in_world is not None,
            "position": position,
            "problem": self.problem,
        }


def frame_name_fields(definition: NodeDefinition) -> tuple[FrameReference, ...]:
    """Every frame-name parameter of a definition that names a frame, in spec order."""
    values = definition.values()
    return tuple(
        FrameReference(spec.json_name, str(values[spec.json_name]))
        for spec in definition.specs
        if spec.value_type is FRAME_NAME and str(values[spec.json_name])
    )


def with_frames_under(
    reference: FrameReference, frames: ReferenceFrameTree
) -> tuple[FrameReference, ...]:
    """A frame and every frame under it in the live tree (an object's own frames)."""
    if not frames.has(reference.frame_name):
        return (reference,)
    found = [reference]
    queue = list(frames.children_of(reference.frame_name))
    while queue:
        name = queue.pop(0)
        found.append(FrameReference(f"{reference.field}/{name}", name))
        queue.extend(frames.children_of(name))
    return tuple(found)


def resolve_references(
    references: Iterable[FrameReference], frames: ReferenceFrameTree
) -> list[ResolvedFrame]:
    """Each reference's pose now; one that does not resolve says why and never raises."""
    resolved = []
    for reference in dict.fromkeys(references):
        try:
            resolved.append(ResolvedFrame(reference, frames.pose_in_world(reference.frame_name)))
        except StackError as error:
            resolved.append(ResolvedFrame(reference, None, f"{reference.field}: {error}"))
    return resolved


def reference_markers(resolved: Iterable[ResolvedFrame]) -> tuple[Marker, ...]:
    """The axes of every frame that resolved, labelled ``frame NAME``, each frame once."""
    markers: list[Marker] = []
    drawn: set[str] = set()
    for item in resolved:
        if item.pose_in_world is not None and item.reference.frame_name not in drawn:
            drawn.add(item.reference.frame_name)
            label = f"frame {item.reference.frame_name}"
            markers.extend(frame_axes(item.pose_in_world, label, REFERENCE_ALPHA))
    return tuple(markers)


def references_line(node_name: str, resolved: list[ResolvedFrame]) -> str:
    """One line under the twin: which frames the node names, and which do not resolve."""
    if not resolved:
        return ""
    shown = [
        f"{item.reference.frame_name} ({item.reference.field})"
        + ("" if item.pose_in_world is not None else " does not resolve")
        for item in resolved
    ]
    return f"{node_name} refers to: " + ", ".join(shown)
