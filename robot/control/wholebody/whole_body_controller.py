"""The whole-body controller's tick: balance, walking and body-part tasks through one QP."""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from robot.command_api.body_part_targets import BodyPartTargets, PoseTarget, standing_targets
from robot.control.wholebody.capture_point_planner import CapturePointReference
from robot.control.wholebody.contact_basis import sole_wrench_basis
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
    PdGains,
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
from robot.model.robot_frames import mid_feet_z_up

FloatArray = npt.NDArray[np.float64]

HAND_GROUPS = ("left_hand", "right_gripper")
SHUT_MARGIN_M = 1e-4
"""A gripper slide target this close to its closed end counts as commanded shut [m]."""
SOLE_FRAMES = {side: f"{side.lower()}_sole" for side in SIDES}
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


class _TaskConstants(NamedTuple):
    # the weights and gains of one parameter set, built once instead of every tick
    momentum_weights: FloatArray
    support_weights: FloatArray
    swing_weights: FloatArray
    swing_gains: PdGains
    pelvis_weights: FloatArray
    pelvis_gains: PdGains
    chest_weights: FloatArray
    chest_gains: PdGains
    palm_weights: FloatArray
    palm_gains: PdGains
    joint_gains: PdGains
    joint_weights: FloatArray
    sole_wrenches: dict[str, FloatArray]
    hand_kp: FloatArray
    hand_kd: FloatArray


class TickTiming(NamedTuple):
    """Where one tick's compute time went [s].

    The stages are on the compute-time clock (wall time unless told otherwise); ``cpu_s`` is
    the whole tick on the CPU-time clock, which leaves out the time the thread waited for a core.
    """

    model_s: float
    assembly_s: float
    solve_s: float
    inverse_dynamics_s: float
    total_s: float
    cpu_s: float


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
        cpu_clock: this thread's CPU-time clock [s]; only timing uses it.
    """

    def __init__(
        self,
        description: RobotDescription,
        *,
        solver: str | QpSolver = "quadprog",
        parameters: ControllerParameters | None = None,
        clock: Callable[[], float] = time.perf_counter,
        cpu_clock: Callable[[], float] = time.thread_time,
    ) -> None:
        self.description = description
        self.parameters = parameters or ControllerParameters()
        self.model = WholeBodyModel(description)
        self.solver = make_solver(solver) if isinstance(solver, str) else solver
        self._clock = clock
        self._cpu_clock = cpu_clock
        self._observed: RobotState | None = None
        self._observe_s = 0.0
        self._observe_cpu_s = 0.0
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
        self._hand_joints = self._actuated[self.hand_actuators]
        self._hand_effort = self._effort[self.hand_actuators]
        self._joint_groups = {
            group: np.array(description.joint_indices(group)) for group in JOINT_WEIGHT_GROUPS
        }
        # one joint task over every weighted joint; the groups are disjoint
        self._task_joints = np.concatenate(list(self._joint_groups.values()))
        self._task_velocities = 6 + self._task_joints
        self._group_masks = {
            group: np.isin(self._task_joints, indices)
            for group, indices in self._joint_groups.items()
        }
        self._constants_of: ControllerParameters | None = None
        self._constants = self._task_constants()
        self._position_lower = np.asarray(description.position_lower, dtype=float)
        self._position_upper = np.asarray(description.position_upper, dtype=float)
        self._last_time_s: float | None = None
        self.icp_error_m = 0.0
        self.icp_error_xy = np.zeros(2)
        p = self.parameters
        self._palm_linear_integral = IntegralFeedback(
            p.palm_linear_ki, p.palm_linear_integral_limit
        )
        self._palm_angular_integral = IntegralFeedback(
            p.palm_angular_ki, p.palm_angular_integral_limit
        )

    def _task_constants(self) -> _TaskConstants:
        p = self.parameters
        if self._constants_of is p:
            return self._constants
        joint_weights = np.zeros(len(self._task_joints))
        for group, mask in self._group_masks.items():
            joint_weights[mask] = float(getattr(p, JOINT_WEIGHT_GROUPS[group]))
        swing_gains = critically_damped(p.swing_kp)
        self._constants = _TaskConstants(
            momentum_weights=np.array(
                [p.momentum_linear_weight_xy] * 2
                + [p.momentum_linear_weight_z]
                + [p.momentum_angular_weight] * 3
            ),
            support_weights=np.array(
                [p.support_foot_linear_weight] * 3 + [p.support_foot_angular_weight] * 3
            ),
            swing_weights=np.array(
                [p.swing_foot_linear_weight] * 3 + [p.swing_foot_angular_weight] * 3
            ),
            swing_gains=swing_gains,
            pelvis_weights=np.full(3, p.pelvis_orientation_weight),
            pelvis_gains=critically_damped(p.pelvis_orientation_kp),
            chest_weights=np.full(3, p.chest_orientation_weight),
            chest_gains=critically_damped(p.chest_orientation_kp),
            palm_weights=np.array([p.palm_linear_weight] * 3 + [p.palm_angular_weight] * 3),
            palm_gains=critically_damped(p.palm_kp),
            joint_gains=critically_damped(p.joint_kp),
            joint_weights=joint_weights,
            sole_wrenches={
                side: sole_wrench_basis(self.model.corners_in_sole[side], p.friction_coefficient)
                for side in SIDES
            },
            hand_kp=np.where(self._gripper_among_hands, p.gripper_kp_n_per_m, p.hand_kp_nm_per_rad),
            hand_kd=np.where(
                self._gripper_among_hands, p.gripper_kd_n_s_per_m, p.hand_kd_nm_s_per_rad
            ),
        )
        self._constants_of = p
        return self._constants

    # -------------------------------------------------------------------------------- tick

    def observe(self, state: RobotState) -> None:
        """Updates the model to the state: the first stage of ``tick``, timed with it.

        A caller that needs the model's frames before the tick (the session's robot frames)
        observes first; the tick of that same state then reuses the update.
        """
        start_cpu_s = self._cpu_clock()
        start_s = self._clock()
        self.model.update(state.q, state.v)
        self._observed = state
        self._observe_s = self._clock() - start_s
        self._observe_cpu_s = self._cpu_clock() - start_cpu_s

    def tick(self, state: RobotState, targets: BodyPartTargets | None = None) -> TickResult:
        """One control tick at the state's time.

        Raises:
            QpFailedError: the QP has no solution; nothing is commanded.
        """
        p = self.parameters
        targets = targets or self.targets
        if self._observed is not state:
            self.observe(state)
        self._observed = None
        start_cpu_s = self._cpu_clock()
        model_s = self._clock()
        now_s = state.time_s
        dt_s = 0.0 if self._last_time_s is None else max(now_s - self._last_time_s, 0.0)
        self._last_time_s = now_s
        model = self.model

        soles = {side: model.pose(SOLE_FRAMES[side]) for side in SIDES}
        walking = self.walking.update(
            now_s, dt_s, soles, state.contacts, self.icp_error_m, self.icp_error_xy
        )
        support = walking.support_sides
        # a foot under a single-foot command is lifted once its trajectory has started
        lifted = targets.lifted_foot if targets.lifted_foot_target is not None else None
        if self.walking.walking:
            lifted = None
        if lifted is not None:
            support = tuple(side for side in support if side != lifted)

        wrenches = self._task_constants().sole_wrenches
        maps = [model.contact_force_map(side, wrenches[side]) for side in support]
        force_map = maps[0] if len(maps) == 1 else np.hstack(maps)
        corners = [model.corner_positions(side)[:, :2] for side in support]
        support_hull = convex_hull(corners[0] if len(corners) == 1 else np.vstack(corners))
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
        torques = generalized[6:][self._actuated]
        np.minimum(torques, self._effort, out=torques)
        np.maximum(torques, -self._effort, out=torques)
        torques[self.hand_actuators] = self._hand_torques(state, targets)
        end_s = self._clock()
        timing = TickTiming(
            self._observe_s,
            assembly_s - model_s,
            solve_s - assembly_s,
            end_s - solve_s,
            end_s - model_s + self._observe_s,
            self._cpu_clock() - start_cpu_s + self._observe_cpu_s,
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
        for bound in (upper, lower):
            np.minimum(bound, limit, out=bound)
            np.maximum(bound, -limit, out=bound)
        return np.minimum(lower, upper), np.maximum(lower, upper)

    def _hand_torques(self, state: RobotState, targets: BodyPartTargets) -> FloatArray:
        # light fingers are driven by joint PD rather than through the QP
        joints = self._hand_joints
        c = self._task_constants()
        kp, kd = c.hand_kp, c.hand_kd
        torques = kp * (targets.joint_positions[joints] - state.q[7:][joints]) + kd * (
            targets.joint_velocities[joints] - state.v[6:][joints]
        )
        limits = self._hand_effort
        if targets.gripper_force_limit_n < math.inf:
            force_limit_n = targets.gripper_force_limit_n
            limits = limits.copy()
            gripper = self._gripper_among_hands
            limits[gripper] = np.minimum(limits[gripper], force_limit_n)
            # Commanded shut, the slides press at the force limit: a thin object (a 24 mm lever)
            # stops them within millimetres of shut, where the PD alone squeezes only a few
            # newtons and the object slips out.
            shut = gripper & (
                targets.joint_positions[joints] <= self._position_lower[joints] + SHUT_MARGIN_M
            )
            torques[shut] = -force_limit_n
        np.minimum(torques, limits, out=torques)
        np.maximum(torques, -limits, out=torques)
        return torques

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
        # the stack's one MidFeetZUp; only its heading and horizontal position are used here
        return mid_feet_z_up(soles["LEFT"], soles["RIGHT"])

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
        self.icp_error_m = math.hypot(float(error[0]), float(error[1]))
        self.icp_error_xy = error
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
        ground_z = sum(float(soles[side].translation[2]) for side in support) / len(support)
        pelvis_z = float(model.translation("pelvis")[2])
        pelvis_velocity_z = float(model.velocity("pelvis")[2])
        height_m = self.standing_pelvis_height_m + targets.pelvis_offset.translation[2]
        # the momentum rate is the net force, gravity included: zero when holding still
        rate[2] = mass * (
            p.height_kp * (ground_z + height_m - pelvis_z) - p.height_kd * pelvis_velocity_z
        )
        rate[3:] = -p.angular_momentum_damping * model.centroidal_momentum[3:]
        return MomentumObjective(rate, self._task_constants().momentum_weights)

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
        c = self._task_constants()
        model = self.model
        tasks = []
        for side in support:
            frame = SOLE_FRAMES[side]
            acceleration = -p.support_foot_damping * model.velocity(frame)
            tasks.append(self._frame_task(frame, frame, acceleration, c.support_weights))
        if walking.swing is not None and walking.swing_side is not None:
            frame = SOLE_FRAMES[walking.swing_side]
            acceleration = pose_feedback(
                walking.swing.pose,
                soles[walking.swing_side],
                model.velocity(frame),
                c.swing_gains,
                c.swing_gains,
                walking.swing.velocity,
                walking.swing.acceleration,
            )
            tasks.append(self._frame_task(frame, frame, acceleration, c.swing_weights))
        if lifted is not None and targets.lifted_foot_target is not None:
            frame = SOLE_FRAMES[lifted]
            target = targets.lifted_foot_target
            acceleration = pose_feedback(
                target.pose,
                soles[lifted],
                model.velocity(frame),
                c.swing_gains,
                c.swing_gains,
                target.velocity,
            )
            tasks.append(self._frame_task(frame, frame, acceleration, c.swing_weights))

        heading = self._heading(walking, soles)
        tasks.append(
            self._orientation_task(
                "pelvis", heading @ targets.pelvis_offset.rotation, c.pelvis_gains, c.pelvis_weights
            )
        )
        # a spine under joint targets turns the chest with it; otherwise the chest is held
        if not targets.spine_in_joint_space:
            chest_desired = (
                heading if targets.chest_orientation is None else targets.chest_orientation
            )
            tasks.append(
                self._orientation_task("chest", chest_desired, c.chest_gains, c.chest_weights)
            )
        self._palm_linear_integral.reset(keep=set(targets.palms))
        self._palm_angular_integral.reset(keep=set(targets.palms))
        for side, target in targets.palms.items():
            tasks.append(self._palm_task(side, target, targets, c, dt_s))
        return tasks

    def _orientation_task(
        self, frame: str, desired: FloatArray, gains: PdGains, weights: FloatArray
    ) -> MotionTask:
        model = self.model
        return MotionTask(
            frame,
            model.jacobian(frame)[3:],
            orientation_feedback(desired, model.rotation(frame), model.velocity(frame)[3:], gains),
            model.drift(frame)[3:],
            weights,
        )

    def _palm_task(
        self,
        side: str,
        target: PoseTarget,
        targets: BodyPartTargets,
        c: _TaskConstants,
        dt_s: float,
    ) -> MotionTask:
        model = self.model
        frame = f"{side.lower()}_palm"
        control = targets.palm_control_frames.get(side, pin.SE3.Identity())
        palm = model.pose(frame)
        actual = palm * control
        velocity = model.velocity(frame)
        # the control frame's origin moves with the palm's angular velocity too
        offset = actual.translation - palm.translation
        velocity = velocity.copy()
        velocity[:3] += np.cross(velocity[3:], offset)
        acceleration = pose_feedback(
            target.pose, actual, velocity, c.palm_gains, c.palm_gains, target.velocity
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
        weights = c.palm_weights
        axes = targets.palm_axis_weights.get(side)
        if axes is not None:
            # rows along the trajectory frame's axes, each with its own weight
            rotation = axes.frame_rotation.T
            jacobian = np.vstack([rotation @ jacobian[:3], rotation @ jacobian[3:]])
            acceleration = np.concatenate(
                [rotation @ acceleration[:3], rotation @ acceleration[3:]]
            )
            drift = np.concatenate([rotation @ drift[:3], rotation @ drift[3:]])
            weights = c.palm_weights * np.concatenate([axes.position, axes.orientation])
        return MotionTask(frame, jacobian, acceleration, drift, weights)

    def _heading(self, walking: WalkingTargets, soles: dict[str, pin.SE3]) -> FloatArray:
        # the pelvis and chest face between the feet; mid-swing, between support and the
        # swing foot's desired pose, which turns smoothly to the landing
        feet = dict(soles)
        if walking.swing is not None and walking.swing_side is not None:
            feet[walking.swing_side] = walking.swing.pose
        return mid_feet_z_up(feet["LEFT"], feet["RIGHT"]).rotation

    def _joint_tasks(self, state: RobotState, targets: BodyPartTargets) -> list[JointTask]:
        c = self._task_constants()
        gains = c.joint_gains
        joints = self._task_joints
        q, v = state.q[7:][joints], state.v[6:][joints]
        desired = gains.kp * (targets.joint_positions[joints] - q) + gains.kd * (
            targets.joint_velocities[joints] - v
        )
        weights = c.joint_weights
        freed = [f"{side.lower()}_arm" for side in targets.palms]
        if targets.chest_orientation is not None:
            freed.append("spine")
        if freed:
            # a task-space target drives these joints; joint space only damps them
            mask = np.logical_or.reduce([self._group_masks[group] for group in freed])
            desired[mask] = -gains.kd * v[mask]
            weights = weights.copy()
            weights[mask] *= FREED_JOINT_WEIGHT_SCALE
        return [JointTask("joints", self._task_velocities, desired, weights)]


__all__ = ["QpFailedError", "TickResult", "TickTiming", "WholeBodyController"]
