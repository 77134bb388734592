"""Weights, gains and limits of the whole-body controller, with units."""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

from robot.control.wholebody.controller_errors import InvalidParameterError

# parameters that must be above zero; every other one must be at least zero
_POSITIVE = (
    "cmp_feedback_gain",
    "joint_acceleration_weight",
    "rho_weight",
    "friction_coefficient",
    "joint_acceleration_limit",
    "joint_limit_horizon_s",
)


@dataclass(frozen=True)
class ControllerParameters:
    """Everything tunable of the whole-body controller.

    Checked when built: every value finite and not negative; the QP regularization, the friction,
    the limits and the CMP gain above zero; the CMP gain above 1 (below it the capture point
    diverges). A bad value raises ``InvalidParameterError`` naming the field.

    Weights are relative: the momentum rows are in N and N m, the motion-task rows in m/s^2 and
    rad/s^2, so a momentum weight counts about the mass squared more than the same task weight.

    Attributes:
        momentum_linear_weight_xy: horizontal linear momentum rate [-].
        momentum_linear_weight_z: vertical linear momentum rate [-].
        momentum_angular_weight: angular momentum rate [-].
        cmp_feedback_gain: ``r = r_ref + k (xi - xi_ref)``, above 1 [-].
        cmp_margin_m: the CMP stays this far inside the support polygon [m].
        height_kp: pelvis height stiffness [1/s^2].
        height_kd: pelvis height damping [1/s].
        angular_momentum_damping: desired angular momentum rate per angular momentum [1/s].
        support_foot_linear_weight: a support foot's linear acceleration [-].
        support_foot_angular_weight: a support foot's angular acceleration [-].
        support_foot_damping: a support foot's desired acceleration per velocity [1/s].
        swing_foot_linear_weight: the swing foot's position [-].
        swing_foot_angular_weight: the swing foot's orientation [-].
        swing_kp: swing foot stiffness, position and orientation [1/s^2].
        pelvis_orientation_weight: [-].
        pelvis_orientation_kp: [1/s^2].
        chest_orientation_weight: [-].
        chest_orientation_kp: [1/s^2].
        palm_linear_weight: a commanded palm's position [-].
        palm_angular_weight: a commanded palm's orientation [-].
        palm_kp: [1/s^2].
        palm_linear_ki: integral gain on a commanded palm's position error, so a steady load
            at the hand (a lever, a door) leaves no steady error [1/s^3].
        palm_linear_integral_limit: the largest acceleration it adds per axis [m/s^2].
        palm_angular_ki: the same on the palm's orientation error [1/s^3].
        palm_angular_integral_limit: [rad/s^2].
        arm_joint_weight: arm joints in joint space [-].
        neck_joint_weight: [-].
        spine_joint_weight: [-].
        hand_joint_weight: fingers and gripper [-].
        leg_posture_weight: the legs' nominal posture, to settle the null space [-].
        joint_kp: joint-space stiffness [1/s^2].
        joint_acceleration_weight: regularization of every qdd [-].
        rho_weight: regularization of every contact multiplier [-].
        rho_min_n: the least force along each friction-cone basis vector [N].
        friction_coefficient: the friction assumed at the soles, margin included [-].
        joint_acceleration_limit: |qdd| of every joint [rad/s^2].
        joint_limit_horizon_s: joint accelerations are bounded so that each joint could stop
            at its position limits within this time [s].
        hand_kp_nm_per_rad: position gain of the finger and gripper motors (PD in the drive).
        hand_kd_nm_s_per_rad: their velocity gain.
        gripper_kp_n_per_m: position gain of the gripper's finger slides (commanded shut, they
            press at the commanded force limit instead).
        gripper_kd_n_s_per_m: their velocity gain.
    """

    momentum_linear_weight_xy: float = 0.05
    momentum_linear_weight_z: float = 0.05
    momentum_angular_weight: float = 0.005
    cmp_feedback_gain: float = 2.0
    cmp_margin_m: float = 0.01
    height_kp: float = 50.0
    height_kd: float = 14.0
    angular_momentum_damping: float = 5.0
    support_foot_linear_weight: float = 50.0
    support_foot_angular_weight: float = 5.0
    support_foot_damping: float = 20.0
    swing_foot_linear_weight: float = 30.0
    swing_foot_angular_weight: float = 5.0
    swing_kp: float = 400.0
    pelvis_orientation_weight: float = 5.0
    pelvis_orientation_kp: float = 100.0
    chest_orientation_weight: float = 5.0
    chest_orientation_kp: float = 100.0
    palm_linear_weight: float = 10.0
    palm_angular_weight: float = 5.0
    palm_kp: float = 150.0
    palm_linear_ki: float = 600.0
    palm_linear_integral_limit: float = 10.0
    palm_angular_ki: float = 300.0
    palm_angular_integral_limit: float = 40.0
    arm_joint_weight: float = 1.0
    neck_joint_weight: float = 1.0
    spine_joint_weight: float = 0.2
    hand_joint_weight: float = 0.1
    leg_posture_weight: float = 0.002
    joint_kp: float = 100.0
    joint_acceleration_weight: float = 1e-4
    rho_weight: float = 1e-5
    rho_min_n: float = 2.0
    friction_coefficient: float = 0.6
    joint_acceleration_limit: float = 300.0
    joint_limit_horizon_s: float = 0.1
    hand_kp_nm_per_rad: float = 100.0
    hand_kd_nm_s_per_rad: float = 5.0
    gripper_kp_n_per_m: float = 4000.0
    gripper_kd_n_s_per_m: float = 40.0

    def __post_init__(self) -> None:
        for spec in fields(self):
            value = getattr(self, spec.name)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise InvalidParameterError(
                    f"controller parameter {spec.name} must be a number, got {value!r}"
                )
            if not math.isfinite(value) or value < 0.0:
                raise InvalidParameterError(
                    f"controller parameter {spec.name} must be finite and not negative, "
                    f"got {value!r}"
                )
            if spec.name in _POSITIVE and value == 0.0:
                raise InvalidParameterError(f"controller parameter {spec.name} must be above 0")
        if self.cmp_feedback_gain <= 1.0:
            raise InvalidParameterError(
                f"controller parameter cmp_feedback_gain must be above 1 (got "
                f"{self.cmp_feedback_gain}): at or below it the capture point is not pulled back"
            )
