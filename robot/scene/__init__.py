"""The robot side of the behavior scene: persistent detections and the objects derived from them.

Pure logic fed with decoded detections, point clouds and robot time; the behavior process's
``PerceptionFeed`` is its LCM edge.
"""

from __future__ import annotations

from robot.scene.persistent_detection import DetectionSettings, PersistentDetection
from robot.scene.persistent_detections import Observation, PersistentDetections

__all__ = [
    "DetectionSettings",
    "Observation",
    "PersistentDetection",
    "PersistentDetections",
]
