"""Per-pixel class labels to instance masks: one connected component per instance."""

from __future__ import annotations

from collections.abc import Sequence

import cv2
import numpy as np
import numpy.typing as npt

# components smaller than this are speckle, not objects [px]
DEFAULT_MIN_AREA_PX = 6


def components(
    labels: npt.NDArray[np.uint8],
    classes: Sequence[str],
    wanted: Sequence[str] | None = None,
    min_area_px: int = DEFAULT_MIN_AREA_PX,
) -> list[tuple[str, npt.NDArray[np.bool_]]]:
    """The connected components (8-connected) of every non-background class.

    Args:
        labels: height x width class index.
        classes: class index -> name; index 0 is background.
        wanted: the classes to look for; None for all but background.
        min_area_px: smaller components are dropped.

    Returns:
        (class name, mask) per component, largest first within each class.
    """
    found: list[tuple[str, npt.NDArray[np.bool_]]] = []
    for index, name in enumerate(classes):
        if index == 0 or (wanted is not None and name not in wanted):
            continue
        binary = (labels == index).astype(np.uint8)
        if not binary.any():
            continue
        count, component_labels, stats, _ = cv2.connectedComponentsWithStats(binary, connectivity=8)
        order = np.argsort(-stats[1:, cv2.CC_STAT_AREA]) + 1
        for label in order[: count - 1]:
            if stats[label, cv2.CC_STAT_AREA] >= min_area_px:
                found.append((name, component_labels == label))
    return found
