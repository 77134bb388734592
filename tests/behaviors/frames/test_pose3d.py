"""Tests of Pose3D: rotation convention, SE3 round trips, derivatives, validation."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given
from hypothesis import strategies as st

from behaviors.frames import FrameError, Pose3D

X_AXIS = np.array([1.0, 0.0, 0.0])
Y_AXIS = np.array([0.0, 1.0, 0.0])
Z_AXIS = np.array([0.0, 0.0, 1.0])

finite_position_m = st.floats(-100.0, 100.0, allow_nan=False)
# Stay away from the pitch +-90 deg singularity, and from +-180 deg where yaw/roll wrap.
regular_yaw_or_roll_deg = st.floats(-179.0, 179.0, allow_nan=False)
regular_pitch_deg = st.floats(-89.0, 89.0, allow_nan=False)


def rotation_x(angle_rad: float) -> np.ndarray:
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rotation_y(angle_rad: float) -> np.ndarray:
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rotation_z(angle_rad: float) -> np.ndarray:
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def skew(vector: np.ndarray) -> np.ndarray:
    x, y, z = vector
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def test_yaw_90_maps_x_to_y() -> None:
    rotation = Pose3D(yaw_deg=90.0).to_se3().rotation
    np.testing.assert_allclose(rotation @ X_AXIS, Y_AXIS, atol=1e-12)


def test_pitch_90_maps_x_to_minus_z() -> None:
    rotation = Pose3D(pitch_deg=90.0).to_se3().rotation
    np.testing.assert_allclose(rotation @ X_AXIS, -Z_AXIS, atol=1e-12)


def test_roll_90_maps_y_to_z() -> None:
    rotation = Pose3D(roll_deg=90.0).to_se3().rotation
    np.testing.assert_allclose(rotation @ Y_AXIS, Z_AXIS, atol=1e-12)


def test_combined_rotation_is_intrinsic_z_y_x() -> None:
    pose = Pose3D(yaw_deg=30.0, pitch_deg=-20.0, roll_deg=75.0)
    expected = rotation_z(math.radians(30.0)) @ rotation_y(math.radians(-20.0))
    expected = expected @ rotation_x(math.radians(75.0))
    np.testing.assert_allclose(pose.to_se3().rotation, expected, atol=1e-12)
    np.testing.assert_allclose(pose.rotation_matrix(), expected, atol=1e-12)


def test_translation_is_position_in_parent() -> None:
    se3 = Pose3D(x=1.5, y=-2.0, z=0.25, yaw_deg=45.0).to_se3()
    np.testing.assert_allclose(se3.translation, [1.5, -2.0, 0.25])
    # The child's origin maps to its position; its x axis points along the yawed direction.
    np.testing.assert_allclose(se3.act(X_AXIS), [1.5 + math.sqrt(0.5), -2.0 + math.sqrt(0.5), 0.25])


def test_identity_is_identity_se3() -> None:
    assert Pose3D.identity() == Pose3D()
    assert Pose3D.identity().to_se3().isIdentity()


@given(
    finite_position_m,
    finite_position_m,
    finite_position_m,
    regular_yaw_or_roll_deg,
    regular_pitch_deg,
    regular_yaw_or_roll_deg,
)
def test_pose_to_se3_and_back_keeps_every_field(
    x: float, y: float, z: float, yaw_deg: float, pitch_deg: float, roll_deg: float
) -> None:
    pose = Pose3D(x, y, z, yaw_deg, pitch_deg, roll_deg)
    back = Pose3D.from_se3(pose.to_se3())
    for name in ("x", "y", "z", "yaw_deg", "pitch_deg", "roll_deg"):
        assert getattr(back, name) == pytest.approx(getattr(pose, name), abs=1e-7), name


@given(
    st.lists(st.floats(-1.0, 1.0), min_size=4, max_size=4),
    st.lists(finite_position_m, min_size=3, max_size=3),
)
def test_se3_to_pose_and_back_keeps_the_transform(
    quaternion_coefficients: list[float], translation_m: list[float]
) -> None:
    quaternion = np.array(quaternion_coefficients)
    if np.linalg.norm(quaternion) < 1e-3:
        quaternion = np.array([0.0, 0.0, 0.0, 1.0])
    quaternion /= np.linalg.norm(quaternion)
    se3 = pin.SE3(pin.Quaternion(quaternion).matrix(), np.array(translation_m))
    back = Pose3D.from_se3(se3).to_se3()
    np.testing.assert_allclose(back.homogeneous, se3.homogeneous, atol=1e-9)


def test_from_se3_keeps_the_rotation_at_the_pitch_singularity() -> None:
    se3 = Pose3D(yaw_deg=40.0, pitch_deg=90.0, roll_deg=10.0).to_se3()
    back = Pose3D.from_se3(se3)
    assert back.pitch_deg == pytest.approx(90.0)
    np.testing.assert_allclose(back.to_se3().rotation, se3.rotation, atol=1e-9)


def test_from_se3_wraps_angles_into_canonical_ranges() -> None:
    back = Pose3D.from_se3(Pose3D(yaw_deg=270.0).to_se3())
    assert back.yaw_deg == pytest.approx(-90.0)


def rotation_of(yaw_deg: float, pitch_deg: float, roll_deg: float) -> np.ndarray:
    return Pose3D(yaw_deg=yaw_deg, pitch_deg=pitch_deg, roll_deg=roll_deg).rotation_matrix()


def finite_difference(
    function: Callable[[float], np.ndarray], angle_rad: float, step_rad: float = 1e-6
) -> np.ndarray:
    """Central difference of a matrix-valued function of one angle."""
    return (function(angle_rad + step_rad) - function(angle_rad - step_rad)) / (2.0 * step_rad)


@pytest.mark.parametrize("yaw_deg, pitch_deg, roll_deg", [(0, 0, 0), (30, -20, 75), (-120, 60, 5)])
def test_yaw_derivative_is_world_z_skew_times_rotation(
    yaw_deg: float, pitch_deg: float, roll_deg: float
) -> None:
    def rotation_at(yaw_rad: float) -> np.ndarray:
        return rotation_of(math.degrees(yaw_rad), pitch_deg, roll_deg)

    yaw_rad = math.radians(yaw_deg)
    numeric = finite_difference(rotation_at, yaw_rad)
    np.testing.assert_allclose(numeric, skew(Z_AXIS) @ rotation_at(yaw_rad), atol=1e-8)


@pytest.mark.parametrize("yaw_deg, pitch_deg, roll_deg", [(0, 0, 0), (30, -20, 75), (-120, 60, 5)])
def test_pitch_derivative_is_skew_of_yawed_y_axis_times_rotation(
    yaw_deg: float, pitch_deg: float, roll_deg: float
) -> None:
    def rotation_at(pitch_rad: float) -> np.ndarray:
        return rotation_of(yaw_deg, math.degrees(pitch_rad), roll_deg)

    pitch_rad = math.radians(pitch_deg)
    # Intrinsic: pitch turns about the y axis after yaw, i.e. about Rz(yaw) @ y in the parent.
    pitch_axis = rotation_z(math.radians(yaw_deg)) @ Y_AXIS
    numeric = finite_difference(rotation_at, pitch_rad)
    np.testing.assert_allclose(numeric, skew(pitch_axis) @ rotation_at(pitch_rad), atol=1e-8)


@pytest.mark.parametrize("yaw_deg, pitch_deg, roll_deg", [(0, 0, 0), (30, -20, 75), (-120, 60, 5)])
def test_roll_derivative_is_rotation_times_body_x_skew(
    yaw_deg: float, pitch_deg: float, roll_deg: float
) -> None:
    def rotation_at(roll_rad: float) -> np.ndarray:
        return rotation_of(yaw_deg, pitch_deg, math.degrees(roll_rad))

    roll_rad = math.radians(roll_deg)
    numeric = finite_difference(rotation_at, roll_rad)
    np.testing.assert_allclose(numeric, rotation_at(roll_rad) @ skew(X_AXIS), atol=1e-8)


def test_pose_is_frozen() -> None:
    pose = Pose3D(x=1.0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        pose.x = 2.0  # type: ignore[misc]


def test_integers_are_stored_as_floats() -> None:
    pose = Pose3D(1, 2, 3, 90, 0, 0)
    assert isinstance(pose.x, float) and isinstance(pose.yaw_deg, float)
    assert pose == Pose3D(1.0, 2.0, 3.0, 90.0, 0.0, 0.0)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_field_is_rejected_with_its_name(bad: float) -> None:
    with pytest.raises(FrameError, match="pitch_deg"):
        Pose3D(pitch_deg=bad)


def test_non_number_field_is_rejected() -> None:
    with pytest.raises(FrameError, match="x must be a number"):
        Pose3D(x="1.0")  # type: ignore[arg-type]


def test_from_se3_rejects_non_finite_transform() -> None:
    with pytest.raises(FrameError, match="non-finite"):
        Pose3D.from_se3(pin.SE3(np.eye(3), np.array([0.0, math.nan, 0.0])))


def test_from_se3_rejects_a_non_se3() -> None:
    with pytest.raises(TypeError, match="pin.SE3"):
        Pose3D.from_se3(np.eye(4))  # type: ignore[arg-type]
