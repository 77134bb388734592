"""What the twin draws for a leaf: its footsteps or its hand goal, resolved in the live frames."""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import NamedTuple

import numpy as np
import pinocchio as pin
from operator_ui.twin.twin_pose import Marker

from behaviors.errors import StackError
from behaviors.frames.reference_frame_tree import ReferenceFrameTree
from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.motion.arm_action_state import ArmActionState
from behaviors.nodes.motion.walk_action_state import WalkActionState
from robot.behavior.motion.trajectory_tracking import authored_pose
from robot.behavior.motion.walk_plan import plan_walk

SOLE_HALF_SIZE_M = (0.11, 0.05, 0.006)
"""A footstep is drawn as a flat box the size of a sole [m]."""
PALM_HALF_SIZE_M = (0.045, 0.012, 0.05)
"""A hand goal is drawn as a thin box the size of a palm [m]."""
SIDE_RGB = {"LEFT": (1.0, 0.3, 0.3), "RIGHT": (0.3, 1.0, 0.35)}
"""Left red, right green (as RDX draws feet and hands)."""
DONE_RGBA = (0.55, 0.55, 0.55, 0.5)
PREVIEW_ALPHA = 0.6
EXECUTING_ALPHA = 0.9


class LeafOverlay(NamedTuple):
    """A leaf's shapes in the twin, and what it says about them.

    Attributes:
        markers: footsteps (sole boxes) or the hand goal (a palm box and a sphere).
        note: one line for the twin's status ("Walk: preview of 6 steps ...").
        problem: why nothing could be drawn (a frame that does not resolve), else "".
    """

    markers: tuple[Marker, ...]
    note: str
    problem: str = ""


def leaf_overlays(leaves: Iterable[NodeState], frames: ReferenceFrameTree) -> list[LeafOverlay]:
    """The overlays of these leaves (the selected and the executing ones), in order.

    An executing walk shows the steps the robot sent (its state's ``plannedFootsteps``; the
    ones done grey); any other walk a preview planned from the robot's stance now, as its
    executor would plan on trigger. An arm leaf in HAND_POSE shows its palm goal resolved in
    the live frames. Leaves of other types, and arm leaves in joint modes, draw nothing.
    A frame that does not resolve gives a problem that names it, never an exception.
    """
    overlays = []
    for state in leaves:
        try:
            overlay = _overlay(state, frames)
        except (StackError, ValueError) as error:
            overlay = LeafOverlay((), "", f"{state.name}: {error}")
        if overlay is not None:
            overlays.append(overlay)
    return overlays


def _overlay(state: NodeState, frames: ReferenceFrameTree) -> LeafOverlay | None:
    if isinstance(state, WalkActionState):
        if state.is_executing and state.planned_footsteps:
            done = int(state.completed_footsteps)
            markers = tuple(
                _sole(
                    (step["x"], step["y"], step["z"]),
                    math.radians(step["yawInDegrees"]),
                    DONE_RGBA if index < done else (*SIDE_RGB[str(step["side"])], EXECUTING_ALPHA),
                    f"{state.name} step {index + 1}",
                )
                for index, step in enumerate(state.planned_footsteps)
            )
            return LeafOverlay(
                markers,
                f"{state.name}: walking, step {done} of {state.total_footsteps} done",
            )
        plan = plan_walk(state.definition, frames)
        markers = tuple(
            _sole(
                tuple(step.sole_in_world.translation),
                _yaw(step.sole_in_world),
                (*SIDE_RGB[step.side], PREVIEW_ALPHA),
                f"{state.name} step {index + 1}",
            )
            for index, step in enumerate(plan.steps)
        )
        return LeafOverlay(
            markers, f"{state.name}: preview of {len(markers)} steps from the stance now"
        )
    if isinstance(state, ArmActionState) and state.definition.mode == "HAND_POSE":
        definition = state.definition
        palm = frames.resolve(
            authored_pose(definition.palm_pose), str(definition.palm_parent_frame_name)
        )
        side = str(definition.side)
        alpha = EXECUTING_ALPHA if state.is_executing else PREVIEW_ALPHA
        position = tuple(float(value) for value in palm.translation)
        rotation = tuple(float(value) for value in palm.rotation.ravel())
        rgba = (*SIDE_RGB[side], alpha)
        return LeafOverlay(
            (
                Marker(position, rgba, f"{state.name} palm", "box", PALM_HALF_SIZE_M, rotation),
                Marker(
                    position,
                    (1.0, 1.0, 1.0, alpha),
                    f"{state.name} palm origin",
                    "sphere",
                    (0.015, 0.0, 0.0),
                ),
            ),
            f"{state.name}: {side.lower()} palm goal at "
            f"({position[0]:.2f}, {position[1]:.2f}, {position[2]:.2f}) m in World",
        )
    return None


def _yaw(transform: pin.SE3) -> float:
    return float(pin.rpy.matrixToRpy(transform.rotation)[2])


def _sole(
    position: tuple[float, ...],
    yaw_rad: float,
    rgba: tuple[float, float, float, float],
    label: str,
) -> Marker:
    rotation = pin.rpy.rpyToMatrix(0.0, 0.0, yaw_rad)
    centre = np.asarray(position, dtype=float) + [0.0, 0.0, SOLE_HALF_SIZE_M[2]]
    return Marker(
        (float(centre[0]), float(centre[1]), float(centre[2])),
        rgba,
        label,
        "box",
        SOLE_HALF_SIZE_M,
        tuple(float(value) for value in rotation.ravel()),
    )
