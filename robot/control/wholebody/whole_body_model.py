"""The controller's own pinocchio model of the humanoid, updated from the state estimate."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from robot.control.wholebody.controller_errors import ControllerError
from robot.model.pinocchio_model import load_pinocchio_model
from robot.model.robot_description import SIDES, RobotDescription

FloatArray = npt.NDArray[np.float64]

GRAVITY_M_PER_S2 = 9.81
# the MJCF bodies and sites the motion tasks act on
TASK_FRAMES: Mapping[str, str] = {
    "pelvis": "pelvis",
    "chest": "chest",
    "head": "head",
    "left_palm": "left_palm",
    "right_palm": "right_palm",
    "left_sole": "left_sole",
    "right_sole": "right_sole",
}


class WholeBodyModel:
    """Rigid-body quantities of one control tick, from pinocchio, never from the simulator.

    ``update`` takes the estimated configuration and velocity; afterwards the mass matrix, the
    nonlinear terms, the centroidal momentum matrix and its drift, frame poses and Jacobians
    (world-aligned, at the frame origin) and the contact-point Jacobians are those of that state.

    Args:
        description: the robot description; its MJCF is loaded by pinocchio.
    """

    def __init__(self, description: RobotDescription) -> None:
        self.description = description
        self.model = load_pinocchio_model(description)
        self.data = self.model.createData()
        self.nv = int(self.model.nv)
        self.total_mass_kg = float(pin.computeTotalMass(self.model))
        self._weight_n = self.total_mass_kg * np.array(self.model.gravity.linear)
        self._below_diagonal = np.tri(self.nv, k=-1, dtype=bool)
        self.frame_ids = {name: self._frame_id(mjcf) for name, mjcf in TASK_FRAMES.items()}
        self.contact_frame_ids = {
            side: [self._frame_id(site) for site in description.sole_contact_sites[side]]
            for side in SIDES
        }
        self.corners_in_sole = {side: self._corners_in_sole(side) for side in SIDES}
        self.q = pin.neutral(self.model)
        self.v = np.zeros(self.nv)
        self.mass_matrix = np.zeros((self.nv, self.nv))
        self.nonlinear_effects = np.zeros(self.nv)
        self.centroidal_matrix = np.zeros((6, self.nv))
        self.centroidal_drift = np.zeros(6)
        self.centroidal_momentum = np.zeros(6)
        self.com_position_m = np.zeros(3)
        self.com_velocity_m_per_s = np.zeros(3)
        # per-update memo of frame quantities: tasks ask for the same frames more than once
        self._memo: dict[tuple[str, str], FloatArray] = {}

    def _frame_id(self, name: str) -> int:
        if not self.model.existFrame(name):
            raise ControllerError(f"frame {name!r} is not in the pinocchio model")
        return int(self.model.getFrameId(name))

    def _corners_in_sole(self, side: str) -> FloatArray:
        # the sole corners ride on the sole's body: fixed offsets in the sole frame
        sole = self.model.frames[self.frame_ids[f"{side.lower()}_sole"]]
        corners = []
        for i in self.contact_frame_ids[side]:
            corner = self.model.frames[i]
            if corner.parentJoint != sole.parentJoint:
                raise ControllerError(
                    f"sole corner {corner.name!r} is not on the body of {sole.name!r}"
                )
            corners.append(sole.placement.actInv(corner.placement).translation)
        offsets = np.array(corners)
        offsets.setflags(write=False)
        return offsets

    def update(self, q: FloatArray, v: FloatArray) -> None:
        """Recomputes everything at configuration ``q`` (pinocchio order) and velocity ``v``.

        One pass of pinocchio's ``computeAllTerms`` gives every quantity: its forward pass
        leaves the joint accelerations of zero ``qdd`` in ``data.a`` (the frame drifts), and
        the floating base's row of the nonlinear terms is the total wrench the body needs,
        from which the centroidal drift follows without a second kinematics pass.
        """
        model, data = self.model, self.data
        self.q, self.v = q, v
        self._memo = {}
        pin.computeAllTerms(model, data, q, v)
        pin.updateFramePlacements(model, data)
        # crba fills the upper triangle only
        mass = np.array(data.M)
        np.copyto(mass, mass.T, where=self._below_diagonal)
        self.mass_matrix = mass
        self.nonlinear_effects = np.array(data.nle)
        self.centroidal_matrix = np.array(data.Ag)
        self.centroidal_momentum = data.hg.vector.copy()
        self.com_position_m = np.array(data.com[0], copy=True)
        self.com_velocity_m_per_s = self.centroidal_momentum[:3] / self.total_mass_kg
        self.centroidal_drift = self._centroidal_drift()

    def _centroidal_drift(self) -> FloatArray:
        # h[:6] is, in the base frame, the wrench that makes the body move at zero qdd against
        # gravity: turned to world axes and moved to the CoM, less the weight, it is A-dot v
        base = self.data.oMi[1]
        rotation = base.rotation
        force = rotation @ self.nonlinear_effects[:3]
        drift = np.empty(6)
        drift[:3] = force + self._weight_n
        drift[3:] = rotation @ self.nonlinear_effects[3:6] + pin.skew(
            base.translation - self.com_position_m
        ) @ force
        return drift

    def pose(self, task_frame: str) -> pin.SE3:
        """The world pose of a task frame (``TASK_FRAMES``); a copy, the caller's to keep."""
        return pin.SE3(self.data.oMf[self.frame_ids[task_frame]])

    def translation(self, task_frame: str) -> FloatArray:
        """The world position of a task frame's origin, shared like ``jacobian``'s arrays [m]."""
        key = ("translation", task_frame)
        if key not in self._memo:
            self._memo[key] = np.array(self.data.oMf[self.frame_ids[task_frame]].translation)
        return self._memo[key]

    def rotation(self, task_frame: str) -> FloatArray:
        """The world orientation of a task frame, shared like ``jacobian``'s arrays."""
        key = ("rotation", task_frame)
        if key not in self._memo:
            self._memo[key] = np.array(self.data.oMf[self.frame_ids[task_frame]].rotation)
        return self._memo[key]

    def jacobian(self, task_frame: str) -> FloatArray:
        """The 6 x nv Jacobian of a task frame: linear then angular velocity in world axes.

        The arrays returned by ``jacobian``, ``velocity`` and ``drift`` are shared until the
        next ``update``: copy before changing them.
        """
        key = ("jacobian", task_frame)
        if key not in self._memo:
            self._memo[key] = np.asarray(
                pin.getFrameJacobian(
                    self.model, self.data, self.frame_ids[task_frame], pin.LOCAL_WORLD_ALIGNED
                )
            )
        return self._memo[key]

    def velocity(self, task_frame: str) -> FloatArray:
        """The frame's linear and angular velocity in world axes [m/s, rad/s]."""
        key = ("velocity", task_frame)
        if key not in self._memo:
            twist = pin.getFrameVelocity(
                self.model, self.data, self.frame_ids[task_frame], pin.LOCAL_WORLD_ALIGNED
            )
            self._memo[key] = np.array(twist.vector)  # linear, then angular
        return self._memo[key]

    def drift(self, task_frame: str) -> FloatArray:
        """J-dot v of a task frame: its classical acceleration at zero joint acceleration."""
        key = ("drift", task_frame)
        if key not in self._memo:
            acceleration = pin.getFrameClassicalAcceleration(
                self.model, self.data, self.frame_ids[task_frame], pin.LOCAL_WORLD_ALIGNED
            )
            self._memo[key] = np.array(acceleration.vector)  # linear, then angular
        return self._memo[key]

    def corner_positions(self, side: str) -> FloatArray:
        """The world positions (4 x 3) of a foot's sole corners, from the sole's pose."""
        frame = f"{side.lower()}_sole"
        translation = self.data.oMf[self.frame_ids[frame]].translation
        return np.asarray(translation + self.corners_in_sole[side] @ self.rotation(frame).T)

    def contact_force_map(self, side: str, wrench_basis_in_sole: FloatArray) -> FloatArray:
        """``J^T W``: the generalized forces (nv x k) of a foot's contact multipliers.

        Args:
            side: ``LEFT`` or ``RIGHT``.
            wrench_basis_in_sole: 6 x k, each multiplier's force and moment at the sole frame's
                origin in sole axes (``contact_basis.sole_wrench_basis``).
        """
        frame = f"{side.lower()}_sole"
        rotation = self.rotation(frame)
        # both halves of every wrench turned to world axes in one product
        in_world = (rotation @ wrench_basis_in_sole.reshape(2, 3, -1)).reshape(6, -1)
        return np.asarray(self.jacobian(frame).T @ in_world)

    def contact_points(self, side: str) -> tuple[FloatArray, FloatArray]:
        """The sole corners of a foot: positions (4 x 3) and stacked linear Jacobians (12 x nv)."""
        ids = self.contact_frame_ids[side]
        positions = np.array([self.data.oMf[i].translation for i in ids])
        jacobian = np.vstack(
            [
                pin.getFrameJacobian(self.model, self.data, i, pin.LOCAL_WORLD_ALIGNED)[:3]
                for i in ids
            ]
        )
        return positions, jacobian
