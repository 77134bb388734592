"""An authored 6-DoF pose: position in metres, yaw/pitch/roll in degrees."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, fields

import numpy as np
import pinocchio as pin

from behaviors.frames.frame_errors import FrameError


@dataclass(frozen=True)
class Pose3D:
    """A pose as a person writes it in a behavior file, relative to some parent frame.

    Orientation is intrinsic Z-Y-X: yaw about z, then pitch about the new y, then roll about the
    new x, so the rotation matrix is ``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)`` (pinocchio's rpy
    convention). Positive pitch tips +x down towards -z. Pitch of +-90 deg is the gimbal-lock
    singularity where only yaw - roll (or yaw + roll) is defined.

    Attributes:
        x: position along the parent's x axis [m].
        y: position along the parent's y axis [m].
        z: position along the parent's z axis [m].
        yaw_deg: rotation about z [deg].
        pitch_deg: rotation about the once-rotated y axis [deg].
        roll_deg: rotation about the twice-rotated x axis [deg].
    """

    x: float = 0.0
    y: float = 0.0
    z: float = 0.0
    yaw_deg: float = 0.0
    pitch_deg: float = 0.0
    roll_deg: float = 0.0

    def __post_init__(self) -> None:
        for field in fields(self):
            value = getattr(self, field.name)
            if isinstance(value, bool) or not isinstance(value, (int, float, np.floating)):
                raise FrameError(f"Pose3D.{field.name} must be a number, got {value!r}")
            if not math.isfinite(value):
                raise FrameError(f"Pose3D.{field.name} must be finite, got {value!r}")
            # Ints and numpy scalars come in from JSON and math; store plain floats so that
            # equality and repr do not depend on where the number came from.
            object.__setattr__(self, field.name, float(value))

    @classmethod
    def identity(cls) -> Pose3D:
        """The pose that coincides with its parent frame."""
        return cls()

    @classmethod
    def from_record(cls, record: Mapping[str, float]) -> Pose3D:
        """The pose of a definition's POSE record (``x`` ... ``rollInDegrees``).

        Raises:
            KeyError: the record lacks one of the six keys.
            FrameError: a value is not a finite number.
        """
        return cls(
            x=record["x"],
            y=record["y"],
            z=record["z"],
            yaw_deg=record["yawInDegrees"],
            pitch_deg=record["pitchInDegrees"],
            roll_deg=record["rollInDegrees"],
        )

    @property
    def position_m(self) -> np.ndarray:
        """The position (x, y, z) as a new array [m]."""
        return np.array([self.x, self.y, self.z])

    def rotation_matrix(self) -> np.ndarray:
        """The 3x3 rotation ``Rz(yaw) @ Ry(pitch) @ Rx(roll)``."""
        return pin.rpy.rpyToMatrix(
            math.radians(self.roll_deg), math.radians(self.pitch_deg), math.radians(self.yaw_deg)
        )

    def to_se3(self) -> pin.SE3:
        """The rigid transform mapping child coordinates into the parent frame."""
        return pin.SE3(self.rotation_matrix(), self.position_m)

    @classmethod
    def from_se3(cls, se3: pin.SE3) -> Pose3D:
        """The pose of a rigid transform.

        Pitch comes back in [-90, 90] deg and yaw and roll in [-180, 180] deg, so angles authored
        outside those ranges return as an equivalent triple. At pitch +-90 deg the split between
        yaw and roll is pinocchio's choice; the rotation is still exact.

        Raises:
            TypeError: ``se3`` is not a ``pin.SE3``.
            FrameError: it holds non-finite numbers.
        """
        if not isinstance(se3, pin.SE3):
            raise TypeError(f"Pose3D.from_se3 expects a pin.SE3, got {type(se3).__name__}")
        if not np.isfinite(se3.homogeneous).all():
            raise FrameError(f"Pose3D.from_se3: transform has non-finite values:\n{se3}")
        roll_rad, pitch_rad, yaw_rad = pin.rpy.matrixToRpy(se3.rotation)
        x_m, y_m, z_m = se3.translation
        return cls(
            x=float(x_m),
            y=float(y_m),
            z=float(z_m),
            yaw_deg=math.degrees(yaw_rad),
            pitch_deg=math.degrees(pitch_rad),
            roll_deg=math.degrees(roll_rad),
        )
