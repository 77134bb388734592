"""A named frame and its rigid transform to its parent frame."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from behaviors.frames.frame_errors import FrameError

# Loose enough for rotations that went through float32 messages and long products, tight enough
# to catch a scaled, sheared or mirrored matrix.
ROTATION_TOLERANCE = 1e-6


def check_transform(transform: pin.SE3, context: str) -> None:
    """Raise unless ``transform`` is a finite rigid transform (orthonormal, right-handed).

    Args:
        transform: the transform to check.
        context: what the transform is for, at the start of the error message.

    Raises:
        TypeError: ``transform`` is not a ``pin.SE3``.
        FrameError: it has non-finite numbers or its rotation is not a proper rotation.
    """
    if not isinstance(transform, pin.SE3):
        raise TypeError(f"{context}: expected a pin.SE3, got {type(transform).__name__}")
    rotation = transform.rotation
    translation = transform.translation
    if not (np.isfinite(rotation).all() and np.isfinite(translation).all()):
        raise FrameError(
            f"{context}: transform has non-finite values "
            f"(translation {translation.tolist()}, rotation {rotation.tolist()})"
        )
    orthonormality_error = float(np.abs(rotation.T @ rotation - np.eye(3)).max())
    if orthonormality_error > ROTATION_TOLERANCE or np.linalg.det(rotation) <= 0.0:
        raise FrameError(
            f"{context}: rotation is not a proper rotation matrix "
            f"(|R^T R - I| = {orthonormality_error:.3g}, det = {np.linalg.det(rotation):.3g})"
        )


class ReferenceFrame:
    """A named frame whose pose relative to its parent can change over time.

    Robot frames are updated every tick from the estimated state; scene object frames when an
    object is re-perceived. A root frame (no parent) is fixed at the identity.

    Attributes:
        name: unique name of the frame in its tree.
        parent_name: name of the parent frame, or None for the root (world).
    """

    __slots__ = ("_name", "_parent_name", "_transform_to_parent")

    def __init__(
        self,
        name: str,
        parent_name: str | None,
        transform_to_parent: pin.SE3 | None = None,
    ) -> None:
        """Create a frame.

        Args:
            name: non-empty frame name.
            parent_name: the parent's name, or None for a root frame.
            transform_to_parent: maps coordinates in this frame into the parent frame
                (``transform_self_to_parent``); identity when omitted. Copied.

        Raises:
            FrameError: bad name, bad transform, or a non-identity transform on a root frame.
        """
        if not isinstance(name, str) or not name.strip():
            raise FrameError(f"frame name must be a non-empty string, got {name!r}")
        if parent_name is not None and (not isinstance(parent_name, str) or not parent_name):
            raise FrameError(f"frame {name!r}: parent name must be a non-empty string or None")
        if parent_name == name:
            raise FrameError(f"frame {name!r} cannot be its own parent")
        transform = pin.SE3.Identity() if transform_to_parent is None else transform_to_parent
        check_transform(transform, f"frame {name!r}")
        if parent_name is None and not transform.isIdentity():
            raise FrameError(f"root frame {name!r} has no parent; its transform must be identity")
        self._name = name
        self._parent_name = parent_name
        self._transform_to_parent = pin.SE3(transform)

    @property
    def name(self) -> str:
        """Unique name of the frame."""
        return self._name

    @property
    def parent_name(self) -> str | None:
        """Name of the parent frame, or None for the root."""
        return self._parent_name

    @property
    def is_root(self) -> bool:
        """Whether this frame has no parent."""
        return self._parent_name is None

    @property
    def transform_to_parent(self) -> pin.SE3:
        """A copy of the transform mapping this frame's coordinates into the parent frame."""
        # pin.SE3's rotation/translation are views, so hand out a copy to keep the frame ours.
        return pin.SE3(self._transform_to_parent)

    @transform_to_parent.setter
    def transform_to_parent(self, transform: pin.SE3) -> None:
        if self.is_root:
            raise FrameError(f"root frame {self._name!r} is fixed; it cannot be moved")
        check_transform(transform, f"cannot update frame {self._name!r}")
        self._transform_to_parent = pin.SE3(transform)

    def __repr__(self) -> str:
        translation = np.round(self._transform_to_parent.translation, 6).tolist()
        return (
            f"ReferenceFrame(name={self._name!r}, parent_name={self._parent_name!r}, "
            f"translation_m={translation})"
        )
