"""Ground-truth metrics of a perceived door: type, hinge side, angle, frame and lever poses."""

from __future__ import annotations

import math
from collections.abc import Mapping

import mujoco
import numpy as np
import numpy.typing as npt
import pinocchio as pin

from robot.model.door_latch import DOOR_HINGE_JOINT
from robot.sim.simulation import Simulation

FloatArray = npt.NDArray[np.float64]
_LEVER_GEOMS = ("door_lever", "door_lever_back")


class DoorTruth:
    """The door of a door world as the simulator knows it, in the perception's conventions.

    Door frame: origin on the ground at the hinge axis, x through the doorway away from the
    robot's side, z up; open angle counter-clockwise positive (``robot.scene``'s conventions).

    Args:
        sim: the simulation of a door world.
    """

    def __init__(self, sim: Simulation) -> None:
        params = sim.world_params
        defaults = {"hinge": "LEFT", "opening": "PUSH"}
        self.hinge = str(params.get("hinge", defaults["hinge"])).upper()
        self.opening = str(params.get("opening", defaults["opening"])).upper()
        self.door_type = f"{self.hinge}_{self.opening}"
        model, data = sim.model, sim.data
        frame_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "door_frame")
        panel_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "door_panel")
        frame_rotation = data.xmat[frame_id].reshape(3, 3)
        self.frame_yaw_rad = math.atan2(frame_rotation[1, 0], frame_rotation[0, 0])
        hinge_m = data.xpos[panel_id].copy()
        hinge_m[2] = 0.0
        self.frame_in_world = pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, self.frame_yaw_rad), hinge_m)
        h = 1.0 if self.hinge == "LEFT" else -1.0
        o = 1.0 if self.opening == "PUSH" else -1.0
        self.open_angle_deg = math.degrees(o * h * sim.joint_position(DOOR_HINGE_JOINT))
        self._levers = {
            name: data.geom_xpos[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name)].copy()
            for name in _LEVER_GEOMS
        }

    def lever_seen_from(self, camera_m: FloatArray) -> FloatArray:
        """The centre of the lever handle on the panel face the camera sees [m]."""
        return min(self._levers.values(), key=lambda p: float(np.linalg.norm(p - camera_m)))


def door_metrics(
    truth: DoorTruth,
    camera_m: FloatArray,
    door_type: str,
    hinge_side: str,
    open_angle_deg: float,
    frame_in_world: pin.SE3,
    lever_m: FloatArray,
) -> Mapping[str, float]:
    """How far a perceived door is from the truth.

    Returns:
        ``door_type_correct`` and ``hinge_side_correct`` (1 or 0), ``open_angle_error_deg``,
        ``door_frame_position_error_m`` (horizontal), ``door_frame_yaw_error_deg``,
        ``lever_position_error_m``.
    """
    yaw = math.atan2(frame_in_world.rotation[1, 0], frame_in_world.rotation[0, 0])
    yaw_error = math.degrees(math.remainder(yaw - truth.frame_yaw_rad, 2.0 * math.pi))
    offset = frame_in_world.translation[:2] - truth.frame_in_world.translation[:2]
    return {
        "door_type_correct": float(door_type == truth.door_type),
        "hinge_side_correct": float(hinge_side == truth.hinge),
        "open_angle_error_deg": abs(open_angle_deg - truth.open_angle_deg),
        "door_frame_position_error_m": float(np.linalg.norm(offset)),
        "door_frame_yaw_error_deg": abs(yaw_error),
        "lever_position_error_m": float(
            np.linalg.norm(np.asarray(lever_m) - truth.lever_seen_from(camera_m))
        ),
    }
