"""Forward kinematics of the humanoid into the named robot frames of a ReferenceFrameTree."""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from behaviors.frames.reference_frame_tree import WORLD_FRAME_NAME, ReferenceFrameTree
from lcmtypes import robot_state_estimate_t
from robot.model.model_errors import UnknownNameError
from robot.model.pinocchio_model import load_pinocchio_model
from robot.model.robot_description import RobotDescription

FloatArray = npt.NDArray[np.float64]

# the order frames are written in; every one is a child of World
ROBOT_FRAME_NAMES = (
    "Pelvis",
    "PelvisZUp",
    "Chest",
    "Head",
    "Camera",
    "LeftPalm",
    "RightPalm",
    "LeftSole",
    "RightSole",
    "MidFeetZUp",
)


def yaw_of(rotation: FloatArray) -> float:
    """The heading of a rotation: the angle of its x axis projected on the ground [rad]."""
    return math.atan2(float(rotation[1, 0]), float(rotation[0, 0]))


def z_up(pose: pin.SE3) -> pin.SE3:
    """The same origin with only the yaw of the orientation kept."""
    return pin.SE3(pin.utils.rpyToMatrix(0.0, 0.0, yaw_of(pose.rotation)), pose.translation.copy())


def mid_feet_z_up(left_sole: pin.SE3, right_sole: pin.SE3) -> pin.SE3:
    """MidFeetZUp: between the soles, on the lower sole's height, the mean sole yaw, z up."""
    position = 0.5 * (left_sole.translation + right_sole.translation)
    position[2] = min(left_sole.translation[2], right_sole.translation[2])
    left_yaw = yaw_of(left_sole.rotation)
    right_yaw = yaw_of(right_sole.rotation)
    # the mean on the circle, so that yaws either side of +-pi average to pi, not 0
    yaw = float(
        np.arctan2(np.sin(left_yaw) + np.sin(right_yaw), np.cos(left_yaw) + np.cos(right_yaw))
    )
    return pin.SE3(pin.utils.rpyToMatrix(0.0, 0.0, yaw), position)


def from_state_message(message: robot_state_estimate_t) -> tuple[pin.SE3, dict[str, float]]:
    """The pelvis pose in world and the joint positions by name of a ROBOT_STATE message."""
    position = message.pelvis_pose.position
    orientation = message.pelvis_pose.orientation
    quaternion = pin.Quaternion(orientation.w, orientation.x, orientation.y, orientation.z)
    quaternion.normalize()
    pelvis = pin.SE3(quaternion.matrix(), np.array([position.x, position.y, position.z]))
    joints = dict(zip(message.joint_names, (float(p) for p in message.position)))
    return pelvis, joints


class RobotFrames:
    """Forward kinematics (pinocchio, from the description's MJCF) to the stack's robot frames.

    The pinocchio model has the free flyer first and then the description's joints in the same
    order, so ``joint_positions`` arrays index like ``description.joint_names``.

    Args:
        description: the robot description.
    """

    def __init__(self, description: RobotDescription) -> None:
        self.description = description
        self.model = load_pinocchio_model(description)
        self.data = self.model.createData()
        self._frame_ids = {
            name: [self.model.getFrameId(source) for source in spec.mjcf_names]
            for name, spec in description.frames.items()
        }

    def joint_array(self, joint_positions: Mapping[str, float]) -> FloatArray:
        """Joint positions by name to an array in description order; missing joints stand.

        Raises:
            UnknownNameError: a name is not a joint of the robot.
        """
        positions = np.array(self.description.standing_posture, dtype=float)
        for name, value in joint_positions.items():
            if name not in self.description.joint_names:
                raise UnknownNameError("joint", name, self.description.joint_names)
            positions[self.description.joint_index(name)] = value
        return positions

    def configuration(
        self, pelvis_pose_in_world: pin.SE3, joint_positions: FloatArray
    ) -> FloatArray:
        """The pinocchio configuration vector (x y z, qx qy qz qw, joints)."""
        quaternion = pin.Quaternion(pelvis_pose_in_world.rotation)
        return np.concatenate(
            [pelvis_pose_in_world.translation, quaternion.coeffs(), joint_positions]
        )

    def forward(self, pelvis_pose_in_world: pin.SE3, joint_positions: FloatArray) -> None:
        """Runs forward kinematics and frame placements into ``self.data``."""
        q = self.configuration(pelvis_pose_in_world, joint_positions)
        pin.forwardKinematics(self.model, self.data, q)
        pin.updateFramePlacements(self.model, self.data)

    def placement(self, mjcf_name: str) -> pin.SE3:
        """The world pose of a pinocchio frame (an MJCF body or site) after ``forward``."""
        return pin.SE3(self.data.oMf[self.model.getFrameId(mjcf_name)])

    def poses_in_world(
        self, pelvis_pose_in_world: pin.SE3, joint_positions: FloatArray
    ) -> dict[str, pin.SE3]:
        """The world pose of every frame of ``ROBOT_FRAME_NAMES``."""
        self.forward(pelvis_pose_in_world, joint_positions)
        return self.poses_from(self.data)

    def poses_from(self, data: pin.Data) -> dict[str, pin.SE3]:
        """The world pose of every frame of ``ROBOT_FRAME_NAMES`` from placements already made.

        Args:
            data: pinocchio data of a model loaded like ``self.model`` (the description's MJCF
                through ``load_pinocchio_model``), its frame placements updated.
        """
        poses: dict[str, pin.SE3] = {}
        for name in ROBOT_FRAME_NAMES:
            if name == "MidFeetZUp":
                continue
            spec = self.description.frame(name)
            pose = pin.SE3(data.oMf[self._frame_ids[name][0]])
            poses[name] = z_up(pose) if spec.z_up else pose
        poses["MidFeetZUp"] = mid_feet_z_up(poses["LeftSole"], poses["RightSole"])
        return poses

    def update(
        self,
        frames: ReferenceFrameTree,
        pelvis_pose_in_world: pin.SE3,
        joint_positions: Mapping[str, float],
    ) -> dict[str, pin.SE3]:
        """Writes the robot frames under World, adding the ones the tree lacks.

        Args:
            frames: the tree to write into.
            pelvis_pose_in_world: the pelvis frame in world.
            joint_positions: by joint name; joints not named take the standing posture.

        Returns:
            The world pose of every robot frame written.

        Raises:
            UnknownNameError: a joint name is not a joint of the robot; the tree is unchanged.
        """
        poses = self.poses_in_world(pelvis_pose_in_world, self.joint_array(joint_positions))
        for name in ROBOT_FRAME_NAMES:
            if frames.has(name):
                frames.update(name, poses[name])
            else:
                frames.add(name, WORLD_FRAME_NAME, poses[name])
        return poses
