"""Damped least-squares inverse kinematics of one frame over a chosen set of joints."""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from robot.model.robot_frames import RobotFrames

FloatArray = npt.NDArray[np.float64]

POSE = "pose"
POSITION = "position"
ORIENTATION = "orientation"


class IkResult(NamedTuple):
    """The outcome of an inverse kinematics solve.

    Attributes:
        joint_positions: all joints, the solved ones changed, in description order [rad].
        position_error_m: distance left between the frame and its target [m].
        angular_error_rad: rotation angle left between them [rad].
        iterations: iterations used.
    """

    joint_positions: FloatArray
    position_error_m: float
    angular_error_rad: float
    iterations: int


def solve_frame_ik(
    frames: RobotFrames,
    pelvis_pose_in_world: pin.SE3,
    joint_positions: FloatArray,
    mjcf_frame: str,
    joint_indices: Sequence[int],
    target_in_world: pin.SE3,
    *,
    control_frame: pin.SE3 | None = None,
    task: str = POSE,
    max_iterations: int = 100,
    damping: float = 1e-3,
    max_step_rad: float = 0.3,
    tolerance: float = 1e-6,
) -> IkResult:
    """Moves ``joint_indices`` so that ``mjcf_frame`` (times ``control_frame``) reaches a target.

    Damped least squares, ``dq = J^T (J J^T + damping^2 I)^-1 e``, on the frame's local error,
    with every iterate clamped to the joint limits, so that an unreachable target ends at the
    closest reachable pose instead of diverging.

    Args:
        frames: the kinematics (its pinocchio data is overwritten).
        pelvis_pose_in_world: the pelvis frame in world, held fixed.
        joint_positions: the start, in description order [rad]; not modified.
        mjcf_frame: the pinocchio frame (an MJCF body or site) to move.
        joint_indices: description indices of the joints to solve for.
        target_in_world: where the controlled frame should go.
        control_frame: the controlled frame in ``mjcf_frame``; identity when None.
        task: POSE (6-D), POSITION or ORIENTATION.
        max_iterations: iteration limit.
        damping: the damping of the least squares [m, rad].
        max_step_rad: the largest joint change per iteration [rad].
        tolerance: stop when the error norm is below this [m, rad].

    Returns:
        The solution and the error left.
    """
    model, data = frames.model, frames.data
    frame_id = model.getFrameId(mjcf_frame)
    offset = pin.SE3.Identity() if control_frame is None else control_frame
    columns = [6 + index for index in joint_indices]
    lower = frames.description.position_lower[list(joint_indices)]
    upper = frames.description.position_upper[list(joint_indices)]
    rows = {POSE: slice(0, 6), POSITION: slice(0, 3), ORIENTATION: slice(3, 6)}[task]
    q_joints = np.array(joint_positions, dtype=float)
    iterations = 0
    for iterations in range(1, max_iterations + 1):
        q = frames.configuration(pelvis_pose_in_world, q_joints)
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacement(model, data, frame_id)
        controlled = data.oMf[frame_id] * offset
        jacobian = pin.computeFrameJacobian(model, data, q, frame_id, pin.LOCAL)
        # the controlled frame's local Jacobian: the palm's, moved to the control frame
        jacobian = offset.inverse().toActionMatrix() @ jacobian
        if task == POSITION:
            # position error in world axes, so that the frame's orientation stays free
            error = target_in_world.translation - controlled.translation
            jacobian_rows = controlled.rotation @ jacobian[0:3, columns]
        else:
            error = pin.log6(controlled.actInv(target_in_world)).vector[rows]
            jacobian_rows = jacobian[rows, columns]
        if np.linalg.norm(error) < tolerance:
            break
        gram = jacobian_rows @ jacobian_rows.T + damping**2 * np.eye(len(error))
        step = jacobian_rows.T @ np.linalg.solve(gram, error)
        largest = np.max(np.abs(step))
        if largest > max_step_rad:
            step *= max_step_rad / largest
        q_joints[list(joint_indices)] = np.clip(q_joints[list(joint_indices)] + step, lower, upper)
    frames.forward(pelvis_pose_in_world, q_joints)
    reached = frames.data.oMf[frame_id] * offset
    return IkResult(
        joint_positions=q_joints,
        position_error_m=float(np.linalg.norm(target_in_world.translation - reached.translation)),
        angular_error_rad=float(
            np.linalg.norm(pin.log3(reached.rotation.T @ target_in_world.rotation))
        ),
        iterations=iterations,
    )
