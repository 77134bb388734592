"""The semantic classes of the worlds, read from geom names, for segmentation renders and detectors.

Every world geom is named (see ``robot.model.worlds``); a geom's class is the first rule below its
name matches. The robot's own geoms and the floor are background: the head camera sees the
robot's hands, and a detector must not report them.
"""

from __future__ import annotations

from collections.abc import Sequence

import mujoco
import numpy as np
import numpy.typing as npt

from robot.model.model_errors import UnknownNameError

# class index -> name; 0 is background, the order is the wire order of segmentation_image_t
SEGMENTATION_CLASSES: tuple[str, ...] = (
    "background",
    "door_panel",
    "door_lever",
    "door_frame",
    "table",
    "cup",
    "box",
)

# (geom name prefix, class name): the first match wins, so the longer prefixes go first
_GEOM_RULES: tuple[tuple[str, str], ...] = (
    ("door_lever", "door_lever"),
    ("door_panel", "door_panel"),
    ("door_frame", "door_frame"),
    ("table", "table"),
    ("cup", "cup"),
    ("box", "box"),
)


def class_of_geom(geom_name: str) -> str:
    """The class of a geom by its name; ``background`` for every unmatched name."""
    for prefix, class_name in _GEOM_RULES:
        if geom_name == prefix or geom_name.startswith(prefix + "_"):
            return class_name
    return "background"


def class_index(class_name: str, classes: Sequence[str] = SEGMENTATION_CLASSES) -> int:
    """The index of a class name.

    Raises:
        UnknownNameError: the name is not one of ``classes``.
    """
    if class_name not in classes:
        raise UnknownNameError("segmentation class", class_name, classes)
    return list(classes).index(class_name)


def geom_class_table(model: mujoco.MjModel) -> npt.NDArray[np.uint8]:
    """Geom id -> class index, for every geom of a model."""
    table = np.zeros(model.ngeom, dtype=np.uint8)
    for geom_id in range(model.ngeom):
        table[geom_id] = SEGMENTATION_CLASSES.index(class_of_geom(model.geom(geom_id).name))
    return table
