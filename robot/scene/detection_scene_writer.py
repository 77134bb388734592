"""Writes the established persistent detections into the behavior scene as YOLO_ONLY objects."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

from behaviors.frames.pose3d import Pose3D
from robot.scene.persistent_detections import Observation, PersistentDetections

DETECTED_ONLY = "YOLO_ONLY"
WORLD = "World"


def pose_record(pose: Pose3D) -> dict[str, float]:
    """A Pose3D as the scene's pose record."""
    return {
        "x": pose.x,
        "y": pose.y,
        "z": pose.z,
        "yawInDegrees": pose.yaw_deg,
        "pitchInDegrees": pose.pitch_deg,
        "rollInDegrees": pose.roll_deg,
    }


class DetectionSceneWriter:
    """Keeps the scene's detected objects equal to the tracker's established ones.

    Each object is a YOLO_ONLY scene object named by the tracker, its pose the filtered centroid
    in World (no rotation), with its acceptance, history size, mean confidence and last-seen
    time. A scene object frozen by an action or an operator freezes its persistent detection
    (it stops moving); one removed from the scene (DELETE_OBJECT, CLEAR_SCENE) is forgotten, so
    it must be established again; one whose detection was deleted leaves the scene.

    Args:
        tracker: the persistent detections.
    """

    def __init__(self, tracker: PersistentDetections) -> None:
        self.tracker = tracker
        self._written: set[str] = set()

    def write(
        self,
        scene: Any,
        now_s: float,
        detections: Iterable[tuple[float, Sequence[Observation]]] = (),
    ) -> None:
        """Feeds new detections, ages the tracker to ``now_s`` and brings the scene up to date.

        Args:
            scene: the robot's ``SceneReplica``.
            now_s: robot time [s].
            detections: (capture time [s], observations) of each image since the last call.
        """
        for name in sorted(self._written - set(scene.objects)):
            self.tracker.forget(name)
        # what was frozen in the scene is frozen before new detections can move it
        for name, item in self.tracker.named():
            existing = scene.objects.get(name)
            if name in self._written and existing is not None and existing.frozen:
                item.frozen = True
        for time_s, observations in detections:
            self.tracker.add(time_s, observations)
        self.tracker.update(now_s)
        current: set[str] = set()
        for name, item in self.tracker.named():
            existing = scene.objects.get(name)
            if existing is not None and name not in self._written:
                continue  # a derived object of that name, not ours to overwrite
            x, y, z = (float(v) for v in item.position_m)
            scene.put(
                name,
                object_type=DETECTED_ONLY,
                parent_frame_name=WORLD,
                pose=pose_record(Pose3D(x, y, z, 0.0, 0.0, 0.0)),
                is_established=item.is_established,
                history_size=len(item.history),
                confidence=item.mean_confidence,
                last_seen_time=item.last_seen_s,
            )
            current.add(name)
        for name in sorted(self._written - current):
            if name in scene.objects:
                scene.remove(name)
        self._written = current
