"""One line about a scene object as the operator's scene replica holds it."""

from __future__ import annotations

from behaviors.sync.scene_replica import SceneReplica


def scene_object_summary(scene: SceneReplica, name: str) -> str:
    """Type, pose, acceptance and door readings of a named scene object, or that it is absent."""
    item = scene.objects.get(name)
    if item is None:
        known = ", ".join(sorted(scene.objects)) or "none"
        return f"'{name}' is not in the behavior scene (objects: {known})"
    pose = item.pose
    text = (
        f"{name} [{item.object_type}] in {item.parent_frame_name} at "
        f"({pose['x']:.3f}, {pose['y']:.3f}, {pose['z']:.3f}) yaw {pose['yawInDegrees']:.1f} deg, "
        f"{'established' if item.is_established else 'not established'}, "
        f"{item.history_size} detections"
    )
    if item.object_type == "DOOR_FRAME":
        text += f"; door {item.door_type}, open {item.open_angle_in_degrees:.1f} deg"
    return text + (" (frozen)" if item.frozen else "")
