"""What the twin draws: the robot's estimated pose, the camera, and markers (pure data)."""

from __future__ import annotations

from typing import Any, NamedTuple


class RobotPose(NamedTuple):
    """The robot as ``ROBOT_STATE`` estimates it.

    Attributes:
        pelvis_position: pelvis origin in world [m].
        pelvis_orientation: pelvis orientation in world, (w, x, y, z) [-].
        joint_positions: joint name -> angle [rad].
    """

    pelvis_position: tuple[float, float, float]
    pelvis_orientation: tuple[float, float, float, float]
    joint_positions: dict[str, float]


def standing_pose(description: Any) -> RobotPose:
    """The robot in its nominal stance, upright over the world origin (a ``RobotDescription``)."""
    return RobotPose(
        (0.0, 0.0, float(description.standing_pelvis_height_m)),
        (1.0, 0.0, 0.0, 0.0),
        {
            name: float(angle)
            for name, angle in zip(description.joint_names, description.standing_posture)
        },
    )


class OrbitCamera(NamedTuple):
    """A free camera orbiting a point.

    Attributes:
        azimuth_deg: heading of the view [deg].
        elevation_deg: negative looks down [deg].
        distance_m: from the point [m].
        lookat: the point, in world [m].
    """

    azimuth_deg: float = 150.0
    elevation_deg: float = -20.0
    distance_m: float = 4.0
    lookat: tuple[float, float, float] = (0.0, 0.0, 0.8)

    def orbit(self, dx_px: float, dy_px: float) -> OrbitCamera:
        """Turn by a mouse drag [px]."""
        elevation = max(-89.0, min(89.0, self.elevation_deg - 0.3 * dy_px))
        return self._replace(azimuth_deg=self.azimuth_deg - 0.3 * dx_px, elevation_deg=elevation)

    def zoom(self, steps: float) -> OrbitCamera:
        """Move closer (positive steps) or away."""
        return self._replace(distance_m=max(0.5, min(30.0, self.distance_m * 0.9**steps)))

    def pan(self, dx_px: float, dy_px: float) -> OrbitCamera:
        """Slide the point in the view plane by a drag [px]."""
        import math

        scale = self.distance_m * 0.002
        azimuth = math.radians(self.azimuth_deg)
        right = (math.sin(azimuth), -math.cos(azimuth))
        x, y, z = self.lookat
        return self._replace(
            lookat=(x - scale * dx_px * right[0], y - scale * dx_px * right[1], z + scale * dy_px)
        )


IDENTITY_ROTATION = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)


class Marker(NamedTuple):
    """A shape the twin draws over the scene (scene object frames, footsteps, hand goals).

    Attributes:
        position: its centre, in world [m].
        rgba: colour [-].
        label: what it is.
        kind: ``sphere``, ``box`` or ``arrow`` (along the rotation's z axis).
        size: a sphere's radius, a box's half extents, an arrow's width, width and length [m].
        rotation: its orientation in world, a row-major 3x3 matrix [-].
    """

    position: tuple[float, float, float]
    rgba: tuple[float, float, float, float]
    label: str
    kind: str = "sphere"
    size: tuple[float, float, float] = (0.05, 0.0, 0.0)
    rotation: tuple[float, ...] = IDENTITY_ROTATION


class TwinCloud:
    """The points of the latest ``POINT_CLOUD`` the twin draws, a bounded few.

    Compared by identity: the panel makes one per message, so the render thread redraws
    only when a new cloud came.

    Attributes:
        utime: capture time of the cloud [us].
        positions: N x 3, in world [m].
        colors: N x 3, 0..1 [-].
    """

    def __init__(self, utime: int, positions: Any, colors: Any) -> None:
        self.utime, self.positions, self.colors = utime, positions, colors

    def __len__(self) -> int:
        return len(self.positions)
