"""Fill the small geometry LCM types (vector, quaternion, pose, wrench) from numpy arrays."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from lcmtypes import pose3d_t, quaternion_t, vector3d_t, wrench3d_t

ArrayLike = npt.ArrayLike


def vector3d(values: ArrayLike) -> vector3d_t:
    """A vector3d_t from three numbers."""
    x, y, z = (float(v) for v in np.asarray(values, dtype=float).reshape(3))
    message = vector3d_t()
    message.x, message.y, message.z = x, y, z
    return message


def quaternion(wxyz: ArrayLike) -> quaternion_t:
    """A quaternion_t from a scalar-first quaternion."""
    w, x, y, z = (float(v) for v in np.asarray(wxyz, dtype=float).reshape(4))
    message = quaternion_t()
    message.w, message.x, message.y, message.z = w, x, y, z
    return message


def pose3d(position: ArrayLike, wxyz: ArrayLike) -> pose3d_t:
    """A pose3d_t from a position [m] and a scalar-first orientation."""
    message = pose3d_t()
    message.position = vector3d(position)
    message.orientation = quaternion(wxyz)
    return message


def wrench3d(force_n: ArrayLike, torque_nm: ArrayLike) -> wrench3d_t:
    """A wrench3d_t from a force [N] and a torque [N*m]."""
    message = wrench3d_t()
    message.force = vector3d(force_n)
    message.torque = vector3d(torque_nm)
    return message
