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
        self._zero_v = np.zeros(self.nv)
        self._lower_triangle = np.tril_indices(self.nv, -1)
        self.frame_ids = {name: self._frame_id(mjcf) for name, mjcf in TASK_FRAMES.items()}
        self.contact_frame_ids = {
            side: [self._frame_id(site) for site in description.sole_contact_sites[side]]
            for side in SIDES
        }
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

    def update(self, q: FloatArray, v: FloatArray) -> None:
        """Recomputes everything at configuration ``q`` (pinocchio order) and velocity ``v``."""
        model, data = self.model, self.data
        self.q, self.v = q, v
        self._memo = {}
        pin.computeAllTerms(model, data, q, v)
        # crba fills the upper triangle only
        mass = np.array(data.M)
        mass[self._lower_triangle] = mass.T[self._lower_triangle]
        self.mass_matrix = mass
        self.nonlinear_effects = np.array(data.nle)
        self.centroidal_matrix = np.array(data.Ag)
        # second-order kinematics with zero acceleration: the drift terms J-dot v
        pin.forwardKinematics(model, data, q, v, self._zero_v)
        pin.updateFramePlacements(model, data)
        pin.computeCentroidalMomentumTimeVariation(model, data, q, v, self._zero_v)
        self.centroidal_drift = data.dhg.vector.copy()
        self.centroidal_momentum = data.hg.vector.copy()
        self.com_position_m = np.array(data.com[0], copy=True)
        self.com_velocity_m_per_s = self.centroidal_momentum[:3] / self.total_mass_kg

    def pose(self, task_frame: str) -> pin.SE3:
        """The world pose of a task frame (``TASK_FRAMES``)."""
        return pin.SE3(self.data.oMf[self.frame_ids[task_frame]])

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
            self._memo[key] = np.concatenate([twist.linear, twist.angular])
        return self._memo[key]

    def drift(self, task_frame: str) -> FloatArray:
        """J-dot v of a task frame: its classical acceleration at zero joint acceleration."""
        key = ("drift", task_frame)
        if key not in self._memo:
            acceleration = pin.getFrameClassicalAcceleration(
                self.model, self.data, self.frame_ids[task_frame], pin.LOCAL_WORLD_ALIGNED
            )
            self._memo[key] = np.concatenate([acceleration.linear, acceleration.angular])
        return self._memo[key]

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
