"""The detector interface: images in, instance masks out; backends are chosen by model name."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
import numpy.typing as npt


class DetectorInput(NamedTuple):
    """One capture, pixel-aligned.

    Attributes:
        color: height x width x 3 RGB, uint8.
        depth_m: height x width depth, 0 where invalid [m].
        segmentation: height x width class index from the simulator, or None (only the
            ``sim_segmentation`` backend needs it).
        segmentation_classes: class index -> name of ``segmentation``.
    """

    color: npt.NDArray[np.uint8]
    depth_m: npt.NDArray[np.float64]
    segmentation: npt.NDArray[np.uint8] | None = None
    segmentation_classes: Sequence[str] = ()


class InstanceMask(NamedTuple):
    """One object instance found in an image.

    Attributes:
        class_name: e.g. ``door_panel``.
        confidence: 0..1 [-].
        mask: height x width, True on the instance's pixels.
    """

    class_name: str
    confidence: float
    mask: npt.NDArray[np.bool_]


class Detector(ABC):
    """A detector backend: a pure function of the images (its randomness is seeded).

    Attributes:
        model_name: the name it is chosen by, written into every detection.
        classes: the class names it can report (background excluded).
    """

    model_name: str
    classes: tuple[str, ...]

    @abstractmethod
    def detect(self, inputs: DetectorInput) -> list[InstanceMask]:
        """The instances in one capture."""
