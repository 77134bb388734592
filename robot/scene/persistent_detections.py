"""Matches each image's detections to persistent objects, and names the established ones."""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from typing import NamedTuple

import numpy as np
import numpy.typing as npt

from robot.scene.persistent_detection import DetectionSettings, PersistentDetection


class Observation(NamedTuple):
    """One detection with a centroid, in robot time.

    Attributes:
        class_name: the detection class.
        confidence: 0..1 [-].
        position_m: its centroid in world [m].
    """

    class_name: str
    confidence: float
    position_m: npt.NDArray[np.float64]


class PersistentDetections:
    """Every persistent object, by scene name.

    Each image's detections are matched to objects of their class within
    ``match_distance_m``, closest pair first, one detection per object; the unmatched start new
    objects. An object gets its scene name (its class name; ``<class>_2``, ``_3``... for more of
    one class) when it is first established, and keeps it until it is deleted.

    Args:
        settings: matching and acceptance.
    """

    def __init__(self, settings: DetectionSettings = DetectionSettings()) -> None:
        self.settings = settings
        self.objects: list[PersistentDetection] = []

    def add(self, time_s: float, observations: Iterable[Observation]) -> None:
        """The detections of one image, taken at ``time_s`` of robot time."""
        pending = list(observations)
        pairs = []
        for d, observation in enumerate(pending):
            for o, item in enumerate(self.objects):
                if item.class_name != observation.class_name:
                    continue
                distance_m = float(np.linalg.norm(item.position_m - observation.position_m))
                if distance_m <= self.settings.match_distance_m:
                    pairs.append((distance_m, d, o))
        used_detections: set[int] = set()
        used_objects: set[int] = set()
        for _, d, o in sorted(pairs):
            if d in used_detections or o in used_objects:
                continue
            used_detections.add(d)
            used_objects.add(o)
            observation = pending[d]
            self.objects[o].add(time_s, observation.position_m, observation.confidence)
        for d, observation in enumerate(pending):
            if d not in used_detections:
                self.objects.append(
                    PersistentDetection(
                        observation.class_name,
                        time_s,
                        observation.position_m,
                        observation.confidence,
                        self.settings,
                    )
                )

    def update(self, now_s: float) -> None:
        """Ages every object: acceptance, naming, and deletion of those unseen too long."""
        kept = []
        for item in self.objects:
            item.update(now_s)
            if item.expired(now_s):
                continue
            kept.append(item)
            if item.is_established and item.scene_name is None:
                item.scene_name = self._free_name(item.class_name, kept)
        self.objects = kept

    def _free_name(self, class_name: str, kept: list[PersistentDetection]) -> str:
        taken = {item.scene_name for item in kept}
        name, number = class_name, 1
        while name in taken:
            number += 1
            name = f"{class_name}_{number}"
        return name

    def named(self) -> Iterator[tuple[str, PersistentDetection]]:
        """(scene name, object) of every object that has been established and not deleted."""
        for item in self.objects:
            if item.scene_name is not None:
                yield item.scene_name, item

    def forget(self, name: str) -> None:
        """Deletes the object of a scene name (the scene removed it); it must re-establish."""
        self.objects = [item for item in self.objects if item.scene_name != name]
