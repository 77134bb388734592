"""The whole-body controller's tick: balance, walking and body-part tasks through one QP."""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from robot.control.wholebody.body_part_targets import BodyPartTargets, standing_targets
from robot.control.wholebody.capture_point_planner import CapturePointReference
from robot.control.wholebody.contact_basis import contact_force_map, friction_basis
from robot.control.wholebody.controller_errors import QpFailedError
from robot.control.wholebody.controller_parameters import ControllerParameters
from robot.control.wholebody.integral_feedback import IntegralFeedback
from robot.control.wholebody.momentum_qp import (
    MomentumObjective,
    Regularization,
    build_qp,
    joint_torques,
)
from robot.control.wholebody.motion_task import (
    JointTask,
    MotionTask,
    critically_damped,
    orientation_feedback,
    pose_feedback,
)
from robot.control.wholebody.qp_solvers import QpSolver, make_solver
from robot.control.wholebody.robot_state import RobotState
from robot.control.wholebody.support_polygon import convex_hull, project_into, shrink
from robot.control.wholebody.walking_state_machine import WalkingStateMachine, WalkingTargets
from robot.control.wholebody.whole_body_model import GRAVITY_M_PER_S2, WholeBodyModel
from robot.model.robot_description import SIDES, RobotDescription
from robot.state.robot_frames import yaw_of

FloatArray = npt.NDArray[np.float64]

HAND_GROUPS = ("left_hand", "right_gripper")
JOINT_WEIGHT_GROUPS = {
    "left_arm": "arm_joint_weight",
    "right_arm": "arm_joint_weight",
    "neck": "neck_joint_weight",
    "spine": "spine_joint_weight",
    "left_hand": "hand_joint_weight",
    "right_gripper": "hand_joint_weight",
    "left_leg": "leg_posture_weight",
    "right_leg": "leg_posture_weight",
}


# joints driven by a task-space target keep this fraction of their joint-space weight
FREED_JOINT_WEIGHT_SCALE = 0.01


class TickTiming(NamedTuple):
    """Where one tick's compute time went [s]."""

    model_s: float
    assembly_s: float
    solve_s: float
    inverse_dynamics_s: float
    total_s: float


class BalanceState(NamedTuple):
    """The capture point of one tick, on the ground [m]."""

    icp_xy: FloatArray
    reference: CapturePointReference
    cmp_xy: FloatArray


class TickResult(NamedTuple):
    """What one tick decided.

    Attributes:
        torques_nm: per actuated joint (description actuator order) [N m, N]; the fingers and
            the gripper get joint PD torques, within the gripper's force limit.
        qdd: the solved generalized accelerations.
        walking: this tick's walking targets.
        balance: the capture point and CMP.
        support_hull_xy: the support polygon (counter-clockwise), on the ground [m].
        timing: compute time per stage.
    """

    torques_nm: FloatArray
    qdd: FloatArray
    walking: WalkingTargets
    balance: BalanceState
    support_hull_xy: FloatArray
    timing: TickTiming


class WholeBodyController:
    """Momentum-based whole-body control of the humanoid from its estimated state.

    Each ``tick`` updates the controller's pinocchio model, advances walking, builds the QP
    (momentum rate from capture-point feedback, motion tasks for the feet, pelvis, chest, palms
    and joints), solves it and turns the answer into joint torques by inverse dynamics.

    Args:
        description: the robot description.
        solver: ``quadprog`` or ``osqp``.
        parameters: weights and gains.
        clock: the compute-time clock [s]; only timing uses it.
    """

    def __init__(
        self,
        description: RobotDescription,
        *,
        solver: str | QpSolver = "quadprog",
        parameters: ControllerParameters | None = None,
        clock: Callable[[], float] = time.perf_counter,
    ) -> None:
        self.description = description
        self.parameters = parameters or ControllerParameters()
        self.model = WholeBodyModel(description)
        self.solver = make_solver(solver) if isinstance(solver, str) else solver
        self._clock = clock
        self._standing = np.array(description.standing_posture, dtype=float)
        q0 = np.concatenate(
            [[0.0, 0.0, description.standing_pelvis_height_m, 0.0, 0.0, 0.0, 1.0], self._standing]
        )
        self.model.update(q0, np.zeros(self.model.nv))
        soles = {side: self.model.pose(f"{side.lower()}_sole") for side in SIDES}
        mid = 0.5 * (soles["LEFT"].translation + soles["RIGHT"].translation)
        self.standing_pelvis_height_m = float(q0[2] - mid[2])
        self.standing_com_height_m = float(self.model.com_position_m[2] - mid[2])
        self.omega_per_s = math.sqrt(GRAVITY_M_PER_S2 / self.standing_com_height_m)
        self.walking = WalkingStateMachine(self.omega_per_s)
        self.targets = standing_targets(self._standing)
        self._actuated = np.array(
            [description.joint_index(n) for n in description.actuator_joint_names]
        )
        self._effort = np.array(description.effort_limits, dtype=float)
        hand_joints = {n for g in HAND_GROUPS for n in description.joint_group(g)}
        self.hand_actuators = np.array(
            [n in hand_joints for n in description.actuator_joint_names], dtype=bool
        )
        gripper = set(description.joint_group("right_gripper"))
        hand_names = [n for n in description.actuator_joint_names if n in hand_joints]
        self._gripper_among_hands = np.array([n in gripper for n in hand_names], dtype=bool)
        self._joint_groups = {
            group: np.array(description.joint_indices(group)) for group in JOINT_WEIGHT_GROUPS
        }
        self._joint_weights = {
            group: np.full(
                len(indices), float(getattr(self.parameters, JOINT_WEIGHT_GROUPS[group]))
            )
            for group, indices in self._joint_groups.items()
        }
        self._velocity_indices = {group: 6 + i for group, i in self._joint_groups.items()}
        self._position_lower = np.asarray(description.position_lower, dtype=float)
        self._position_upper = np.asarray(description.position_upper, dtype=float)
        self._last_time_s: float | None = None
        self.icp_error_m = 0.0
        p = self.parameters
        self._palm_linear_integral = IntegralFeedback(
            p.palm_linear_ki, p.palm_linear_integral_limit
        )
        self._palm_angular_integral = IntegralFeedback(
            p.palm_angular_ki, p.palm_angular_integral_limit
        )

    # -------------------------------------------------------------------------------- tick

    def tick(self, state: RobotState, targets: BodyPartTargets | None = None) -> TickResult:
        """One control tick at the state's time.

        Raises:
            QpFailedError: the QP has no solution; nothing is commanded.
        """
        p = self.parameters
        targets = targets or self.targets
        start_s = self._clock()
        now_s = state.time_s
        dt_s = 0.0 if self._last_time_s is None else max(now_s - self._last_time_s, 0.0)
        self._last_time_s = now_s
        model = self.model
        model.update(state.q, state.v)
        model_s = self._clock()

        soles = {side: model.pose(f"{side.lower()}_sole") for side in SIDES}
        walking = self.walking.update(now_s, dt_s, soles, state.contacts, self.icp_error_m)
        support = walking.support_sides
        # a foot under a single-foot command is lifted once its trajectory has started
        lifted = targets.lifted_foot if targets.lifted_foot_target is not None else None
        if self.walking.walking:
            lifted = None
        if lifted is not None:
            support = tuple(side for side in support if side != lifted)

        maps, polygon = [], []
        for side in support:
            points, jacobian = model.contact_points(side)
            basis = friction_basis(soles[side].rotation, p.friction_coefficient)
            maps.append(contact_force_map(jacobian, basis))
            polygon.append(points[:, :2])
        force_map = np.hstack(maps)
        support_hull = convex_hull(np.vstack(polygon))
        hull = shrink(support_hull, p.cmp_margin_m)

        balance = self._balance(walking, soles, support, targets, hull)
        momentum = self._momentum_objective(balance, soles, support, targets)
        motion_tasks = self._motion_tasks(walking, soles, support, targets, lifted, dt_s)
        joint_tasks = self._joint_tasks(state, targets)
        lower, upper = self._acceleration_bounds(state)
        problem = build_qp(
            mass_matrix=model.mass_matrix,
            nonlinear_effects=model.nonlinear_effects,
            centroidal_matrix=model.centroidal_matrix,
            centroidal_drift=model.centroidal_drift,
            contact_force_map=force_map,
            momentum=momentum,
            motion_tasks=motion_tasks,
            joint_tasks=joint_tasks,
            regularization=Regularization(p.joint_acceleration_weight, p.rho_weight),
            rho_min=p.rho_min_n,
            joint_acceleration_lower=lower,
            joint_acceleration_upper=upper,
        )
        assembly_s = self._clock()
        solution = self.solver.solve(problem)
        solve_s = self._clock()
        generalized = joint_torques(solution, model.mass_matrix, model.nonlinear_effects, force_map)
        torques = np.clip(generalized[6:][self._actuated], -self._effort, self._effort)
        torques[self.hand_actuators] = self._hand_torques(state, targets)
        end_s = self._clock()
        timing = TickTiming(
            model_s - start_s,
            assembly_s - model_s,
            solve_s - assembly_s,
            end_s - solve_s,
            end_s - start_s,
        )
        return TickResult(torques, solution[: model.nv], walking, balance, support_hull, timing)

    def _acceleration_bounds(self, state: RobotState) -> tuple[FloatArray, FloatArray]:
        # the limit, and no faster than stops each joint at its position limits within the
        # horizon; a joint already past a limit may only come back
        p = self.parameters
        horizon_s = p.joint_limit_horizon_s
        q, v = state.q[7:], state.v[6:]
        upper = 2.0 * (self._position_upper - q - v * horizon_s) / horizon_s**2
        lower = 2.0 * (self._position_lower - q - v * horizon_s) / horizon_s**2
        limit = p.joint_acceleration_limit
        upper = np.clip(upper, -limit, limit)
        lower = np.clip(lower, -limit, limit)
        return np.minimum(lower, upper), np.maximum(lower, upper)

    def _hand_torques(self, state: RobotState, targets: BodyPartTargets) -> FloatArray:
        # light fingers are driven by joint PD rather than through the QP
        p = self.parameters
        joints = self._actuated[self.hand_actuators]
        # the gripper is stiff so that, closed on an object, it squeezes at its force limit
        kp = np.where(self._gripper_among_hands, p.gripper_kp_n_per_m, p.hand_kp_nm_per_rad)
        kd = np.where(self._gripper_among_hands, p.gripper_kd_n_s_per_m, p.hand_kd_nm_s_per_rad)
        torques = kp * (targets.joint_positions[joints] - state.q[7:][joints]) + kd * (
            targets.joint_velocities[joints] - state.v[6:][joints]
        )
        limits = self._effort[self.hand_actuators].copy()
        limits[self._gripper_among_hands] = np.minimum(
            limits[self._gripper_among_hands], targets.gripper_force_limit_n
        )
        return np.asarray(np.clip(torques, -limits, limits), dtype=float)

    # ------------------------------------------------------------------------------ balance

    def _rest_xy(
        self, soles: dict[str, pin.SE3], support: tuple[str, ...], targets: BodyPartTargets
    ) -> FloatArray:
        if len(support) == 1:
            return np.asarray(soles[support[0]].translation[:2], dtype=float)
        if targets.lifted_foot is not None:
            # the weight moves onto the other foot before this one lifts
            other = SIDES[1 - SIDES.index(targets.lifted_foot)]
            return np.asarray(soles[other].translation[:2], dtype=float)
        mid = self._mid_feet(soles)
        return np.asarray(mid.act(targets.pelvis_offset.translation)[:2], dtype=float)

    @staticmethod
    def _mid_feet(soles: dict[str, pin.SE3]) -> pin.SE3:
        yaw_left, yaw_right = yaw_of(soles["LEFT"].rotation), yaw_of(soles["RIGHT"].rotation)
        yaw = yaw_left + 0.5 * math.remainder(yaw_right - yaw_left, 2.0 * math.pi)
        middle = 0.5 * (soles["LEFT"].translation + soles["RIGHT"].translation)
        return pin.SE3(pin.utils.rpyToMatrix(0.0, 0.0, yaw), middle)

    def _balance(
        self,
        walking: WalkingTargets,
        soles: dict[str, pin.SE3],
        support: tuple[str, ...],
        targets: BodyPartTargets,
        hull: FloatArray,
    ) -> BalanceState:
        model = self.model
        omega = self.omega_per_s
        icp = model.com_position_m[:2] + model.com_velocity_m_per_s[:2] / omega
        reference = walking.capture_point
        if not self.walking.walking:
            rest = self._rest_xy(soles, support, targets)
            reference = CapturePointReference(rest, np.zeros(2), rest.copy())
        error = icp - reference.icp_xy
        self.icp_error_m = float(np.linalg.norm(error))
        cmp_xy = reference.cmp_xy + self.parameters.cmp_feedback_gain * error
        cmp_xy = project_into(hull, cmp_xy)
        return BalanceState(icp, reference, cmp_xy)

    def _momentum_objective(
        self,
        balance: BalanceState,
        soles: dict[str, pin.SE3],
        support: tuple[str, ...],
        targets: BodyPartTargets,
    ) -> MomentumObjective:
        p = self.parameters
        model = self.model
        mass = model.total_mass_kg
        rate = np.zeros(6)
        rate[:2] = mass * self.omega_per_s**2 * (model.com_position_m[:2] - balance.cmp_xy)
        ground_z = float(np.mean([soles[side].translation[2] for side in support]))
        pelvis = model.pose("pelvis")
        pelvis_velocity = model.velocity("pelvis")
        height_m = self.standing_pelvis_height_m + targets.pelvis_offset.translation[2]
        # the momentum rate is the net force, gravity included: zero when holding still
        rate[2] = mass * (
            p.height_kp * (ground_z + height_m - pelvis.translation[2])
            - p.height_kd * pelvis_velocity[2]
        )
        rate[3:] = -p.angular_momentum_damping * model.centroidal_momentum[3:]
        weights = np.array(
            [
                p.momentum_linear_weight_xy,
                p.momentum_linear_weight_xy,
                p.momentum_linear_weight_z,
                p.momentum_angular_weight,
                p.momentum_angular_weight,
                p.momentum_angular_weight,
            ]
        )
        return MomentumObjective(rate, weights)

    # --------------------------------------------------------------------------- motion tasks

    def _frame_task(
        self, name: str, frame: str, acceleration: FloatArray, weights: FloatArray
    ) -> MotionTask:
        return MotionTask(
            name,
            self.model.jacobian(frame),
            acceleration,
            self.model.drift(frame),
            weights,
        )

    def _motion_tasks(
        self,
        walking: WalkingTargets,
        soles: dict[str, pin.SE3],
        support: tuple[str, ...],
        targets: BodyPartTargets,
        lifted: str | None,
        dt_s: float,
    ) -> list[MotionTask]:
        p = self.parameters
        model = self.model
        tasks = []
        support_weights = np.array(
            [p.support_foot_linear_weight] * 3 + [p.support_foot_angular_weight] * 3
        )
        for side in support:
            frame = f"{side.lower()}_sole"
            acceleration = -p.support_foot_damping * model.velocity(frame)
            tasks.append(self._frame_task(frame, frame, acceleration, support_weights))
        swing_gains = critically_damped(p.swing_kp)
        swing_weights = np.array(
            [p.swing_foot_linear_weight] * 3 + [p.swing_foot_angular_weight] * 3
        )
        if walking.swing is not None and walking.swing_side is not None:
            frame = f"{walking.swing_side.lower()}_sole"
            acceleration = pose_feedback(
                walking.swing.pose,
                soles[walking.swing_side],
                model.velocity(frame),
                swing_gains,
                swing_gains,
                walking.swing.velocity,
                walking.swing.acceleration,
            )
            tasks.append(self._frame_task(frame, frame, acceleration, swing_weights))
        if lifted is not None and targets.lifted_foot_target is not None:
            frame = f"{lifted.lower()}_sole"
            target = targets.lifted_foot_target
            acceleration = pose_feedback(
                target.pose,
                soles[lifted],
                model.velocity(frame),
                swing_gains,
                swing_gains,
                target.velocity,
            )
            tasks.append(self._frame_task(frame, frame, acceleration, swing_weights))

        heading = self._heading(walking, soles)
        pelvis_desired = heading @ targets.pelvis_offset.rotation
        pelvis = model.pose("pelvis")
        jacobian = model.jacobian("pelvis")
        tasks.append(
            MotionTask(
                "pelvis",
                jacobian[3:],
                orientation_feedback(
                    pelvis_desired,
                    pelvis.rotation,
                    model.velocity("pelvis")[3:],
                    critically_damped(p.pelvis_orientation_kp),
                ),
                model.drift("pelvis")[3:],
                np.full(3, p.pelvis_orientation_weight),
            )
        )
        # a spine under joint targets turns the chest with it; otherwise the chest is held
        if not targets.spine_in_joint_space:
            chest_desired = (
                heading if targets.chest_orientation is None else targets.chest_orientation
            )
            tasks.append(
                MotionTask(
                    "chest",
                    model.jacobian("chest")[3:],
                    orientation_feedback(
                        chest_desired,
                        model.pose("chest").rotation,
                        model.velocity("chest")[3:],
                        critically_damped(p.chest_orientation_kp),
                    ),
                    model.drift("chest")[3:],
                    np.full(3, p.chest_orientation_weight),
                )
            )
        palm_gains = critically_damped(p.palm_kp)
        self._palm_linear_integral.reset(keep=set(targets.palms))
        self._palm_angular_integral.reset(keep=set(targets.palms))
        palm_weights = np.array([p.palm_linear_weight] * 3 + [p.palm_angular_weight] * 3)
        for side, target in targets.palms.items():
            frame = f"{side.lower()}_palm"
            control = targets.palm_control_frames.get(side, pin.SE3.Identity())
            actual = model.pose(frame) * control
            velocity = model.velocity(frame)
            # the control frame's origin moves with the palm's angular velocity too
            offset = actual.translation - model.pose(frame).translation
            velocity = velocity.copy()
            velocity[:3] += np.cross(velocity[3:], offset)
            acceleration = pose_feedback(
                target.pose, actual, velocity, palm_gains, palm_gains, target.velocity
            )
            # world axes, as pose_feedback's: the load a hand holds is fixed in the world
            acceleration[:3] += self._palm_linear_integral.update(
                side, target.pose.translation - actual.translation, dt_s
            )
            acceleration[3:] += self._palm_angular_integral.update(
                side, actual.rotation @ pin.log3(actual.rotation.T @ target.pose.rotation), dt_s
            )
            jacobian = model.jacobian(frame).copy()
            jacobian[:3] -= pin.skew(offset) @ jacobian[3:]
            drift = model.drift(frame)
            weights = palm_weights
            axes = targets.palm_axis_weights.get(side)
            if axes is not None:
                # rows along the trajectory frame's axes, each with its own weight
                rotation = axes.frame_rotation.T
                jacobian = np.vstack([rotation @ jacobian[:3], rotation @ jacobian[3:]])
                acceleration = np.concatenate(
                    [rotation @ acceleration[:3], rotation @ acceleration[3:]]
                )
                drift = np.concatenate([rotation @ drift[:3], rotation @ drift[3:]])
                weights = palm_weights * np.concatenate([axes.position, axes.orientation])
            tasks.append(MotionTask(frame, jacobian, acceleration, drift, weights))
        return tasks

    def _heading(self, walking: WalkingTargets, soles: dict[str, pin.SE3]) -> FloatArray:
        # the pelvis and chest face between the feet; mid-swing, between support and the
        # swing foot's desired pose, which turns smoothly to the landing
        feet = dict(soles)
        if walking.swing is not None and walking.swing_side is not None:
            feet[walking.swing_side] = walking.swing.pose
        return np.asarray(self._mid_feet(feet).rotation, dtype=float)

    def _joint_tasks(self, state: RobotState, targets: BodyPartTargets) -> list[JointTask]:
        p = self.parameters
        gains = critically_damped(p.joint_kp)
        q, v = state.q[7:], state.v[6:]
        tasks = []
        freed = {f"{side.lower()}_arm" for side in targets.palms}
        if targets.chest_orientation is not None:
            freed.add("spine")
        for group, indices in self._joint_groups.items():
            weights = self._joint_weights[group]
            if group in freed:
                # a task-space target drives these joints; joint space only damps them
                desired = -gains.kd * v[indices]
                weights = weights * FREED_JOINT_WEIGHT_SCALE
            else:
                desired = gains.kp * (targets.joint_positions[indices] - q[indices]) + gains.kd * (
                    targets.joint_velocities[indices] - v[indices]
                )
            tasks.append(JointTask(group, self._velocity_indices[group], desired, weights))
        return tasks


__all__ = ["QpFailedError", "TickResult", "TickTiming", "WholeBodyController"]
