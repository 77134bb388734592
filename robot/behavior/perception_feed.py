"""The LCM edge that feeds the behavior scene from perception: DETECTIONS and POINT_CLOUD."""

from __future__ import annotations

from typing import Any

import numpy as np

from lcmtypes import channels
from lcmtypes.guarded_edge import GuardedEdge
from robot.behavior.execution_context import ExecutionContext
from robot.scene.detection_scene_writer import DetectionSceneWriter
from robot.scene.persistent_detection import DetectionSettings
from robot.scene.persistent_detections import Observation, PersistentDetections
from robot.scene.scene_point_cloud import ScenePointCloud, from_message



class PerceptionFeed:
    """Turns perception's messages into persistent detections, scene objects and the cloud.

    Each tick, the detection lists received since the last one feed the persistent detections
    (their capture utime is their robot time), the established objects are written into the
    scene, and the newest point cloud is handed to the tick's context for the scene actions
    that search it (door frame, approach table). Messages come through the process's guarded
    edge, which counts and drops bad ones.

    Args:
        lc: the process's guarded edge (or an LCM handle).
        settings: the persistent detections' matching and acceptance.
    """

    def __init__(self, lc: Any, settings: DetectionSettings = DetectionSettings()) -> None:
        self.tracker = PersistentDetections(settings)
        self.writer = DetectionSceneWriter(self.tracker)
        self.point_cloud: ScenePointCloud | None = None
        self.last_detections_time_s: float | None = None
        self._detections: list[Any] = []
        edge = GuardedEdge.of(lc)
        edge.subscribe(channels.DETECTIONS, self._detection_list)
        edge.subscribe(channels.POINT_CLOUD, self._cloud)

    def _detection_list(self, channel: str, message: Any) -> None:
        self._detections.append(message)

    def _cloud(self, channel: str, message: Any) -> None:
        self.point_cloud = from_message(message)

    def fill(self, context: ExecutionContext) -> None:
        """Feed the received detections into the scene and the newest cloud into the context."""
        received, self._detections = self._detections, []
        images = []
        for message in received:
            observations = [
                Observation(
                    str(d.class_name),
                    float(d.confidence),
                    np.array([d.centroid.x, d.centroid.y, d.centroid.z]),
                )
                for d in message.detections
                if d.has_centroid
            ]
            images.append((message.utime / 1e6, observations))
            self.last_detections_time_s = message.utime / 1e6
        if context.scene is not None:
            self.writer.write(context.scene, context.now_s, images)
        context.point_cloud = self.point_cloud
        context.last_detections_time_s = self.last_detections_time_s
