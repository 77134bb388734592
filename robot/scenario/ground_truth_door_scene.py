"""Development aid: the door's scene objects made from the simulator's ground truth.

Perception fills the behavior scene on the real stack. Until it does, the door scenario's
``detector=ground_truth_scene`` puts the door objects there from GROUND_TRUTH and the world's
known geometry, so manipulation can be developed on its own. It is never a default and the
scenario reports it; nothing the robot decides may depend on it otherwise.

The objects, all in ``World`` (the sim's world, which the estimator's world starts on):

- ``door_panel`` and ``door_lever`` (YOLO_ONLY): the panel's centroid and the robot-side lever
  handle's centre, oriented like the panel.
- ``DoorPanel`` (DOOR_PANEL): origin at the centre of the robot-side lever handle's axis (at
  rest), where perception puts it (``robot.scene.door_panel_estimate``), +x along the panel
  toward its centroid (the hinge side), z up.
- ``DoorFrame`` (DOOR_FRAME): origin on the floor on the hinge axis, +x the closed door's normal
  pointing away from the robot's side of the doorway, z up; its door type and open angle are
  the world's (the angle counter-clockwise positive seen from above, as perception's).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
import pinocchio as pin

from behaviors.frames.pose3d import Pose3D
from robot.model.door_geometry import LEVER_LENGTH_M, door_layout, hinge_sign, opening_sign
from robot.model.door_latch import DOOR_HINGE_JOINT
from robot.scene.detection_scene_writer import pose_record

UPDATE_PERIOD_S = 0.1
"""Robot time between updates of the objects [s]."""
DERIVED = ("DOOR_PANEL", "DOOR_FRAME")
"""Object types a scene action derives from perception unless the object is frozen: the aid
puts them frozen, so the actions take the ground truth as given, and keeps them on it."""
HISTORY_SIZE = 30
"""The detection history the objects claim (like a stable persistent detection)."""


def _se3(pose: Any) -> pin.SE3:
    q = pose.orientation
    rotation = pin.Quaternion(q.w, q.x, q.y, q.z).toRotationMatrix()
    p = pose.position
    return pin.SE3(rotation, np.array([p.x, p.y, p.z]))


def _z_up(origin: np.ndarray, x_direction: np.ndarray) -> pin.SE3:
    yaw = math.atan2(x_direction[1], x_direction[0])
    return pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, yaw), np.asarray(origin, dtype=float))


def door_objects_in_world(
    truth: Any, hinge: str, opening: str, width_m: float, lever_height_m: float
) -> dict[str, tuple[str, pin.SE3, dict[str, Any]]]:
    """The door's scene objects from one ground-truth message.

    Args:
        truth: a ``ground_truth_t`` of the door world.
        hinge, opening, width_m, lever_height_m: the world's door parameters.

    Returns:
        Object name to (object type, pose in world, further status fields).

    Raises:
        KeyError: the message has no door (not the door world).
    """
    bodies = dict(zip(truth.body_names, truth.body_poses))
    frame_in_world = _se3(bodies["door_frame"])
    panel_in_world = _se3(bodies["door_panel"])
    joints = dict(zip(truth.world_joint_names, truth.world_joint_positions))
    # counter-clockwise positive seen from above, as perception reports it: a left-hinged door
    # opens positive when pushed, a right-hinged one negative
    turn = hinge_sign(hinge) * opening_sign(opening)
    angle_deg = turn * math.degrees(float(joints[DOOR_HINGE_JOINT]))
    layout = door_layout(hinge, opening, width_m, lever_height_m)
    # the handle's centre: half its length from the pivot toward the hinge, as perceived
    handle_center_in_lever = np.array(
        [layout.handle_in_lever[0], hinge_sign(hinge) * LEVER_LENGTH_M / 2, 0.0]
    )
    handle_in_world = panel_in_world.act(layout.lever_pivot_in_panel + handle_center_in_lever)
    centroid_in_world = panel_in_world.act(layout.panel_center_in_panel)
    # along the panel toward the hinge: the panel body's y axis points from the free edge to it
    sign = 1.0 if hinge == "LEFT" else -1.0
    along_panel = sign * panel_in_world.rotation[:, 1]
    panel_yaw_frame = _z_up(np.zeros(3), panel_in_world.rotation[:, 0])
    door_panel = _z_up(handle_in_world, along_panel)
    door_frame = _z_up(
        np.array([*panel_in_world.translation[:2], frame_in_world.translation[2]]),
        frame_in_world.rotation[:, 0],
    )
    return {
        "door_panel": (
            "YOLO_ONLY",
            pin.SE3(panel_yaw_frame.rotation, centroid_in_world),
            {},
        ),
        "door_lever": ("YOLO_ONLY", pin.SE3(panel_yaw_frame.rotation, handle_in_world), {}),
        "DoorPanel": ("DOOR_PANEL", door_panel, {}),
        "DoorFrame": (
            "DOOR_FRAME",
            door_frame,
            {"door_type": f"{hinge}_{opening}", "open_angle_in_degrees": angle_deg},
        ),
    }


class GroundTruthDoorScene:
    """Keeps the door objects of a behavior scene on the ground truth (a development aid).

    Every ``UPDATE_PERIOD_S`` of robot time it (re)creates the objects that are missing and
    moves them: a frozen detected object keeps its pose, as with perception; the derived door
    panel and door frame are put frozen (so scene actions take them as given rather than
    deriving them from perception) and always follow the ground truth.

    With ``miss_first_grasp_m`` the door panel object is put that much too low (the lever's own
    detection stays true) until ``clear_miss`` (the harness calls it once the grasps that are to
    miss have failed, ``robot.scenario.grasp_miss``), as a perception error would, so the grasps
    miss and the tree's own retry must recover.

    Args:
        params: the door world's parameters (``hinge``, ``opening``, ``width_m``,
            ``lever_height_m``) and optionally ``miss_first_grasp_m``.
    """

    def __init__(self, params: Mapping[str, Any]) -> None:
        self.hinge = str(params["hinge"]).upper()
        self.opening = str(params["opening"]).upper()
        self.width_m = float(params["width_m"])
        self.lever_height_m = float(params["lever_height_m"])
        self.miss_m = float(params.get("miss_first_grasp_m", 0.0))
        self.last_update_s = -math.inf
        self.updates = 0

    def clear_miss(self) -> None:
        """From now on put the objects where they are."""
        if self.miss_m:
            self.miss_m = 0.0
            self.last_update_s = -math.inf

    def update(self, scene: Any, truth: Any) -> bool:
        """Put the objects of one ground-truth message into ``scene``; False when not due."""
        now_s = truth.utime * 1e-6
        if now_s - self.last_update_s < UPDATE_PERIOD_S:
            return False
        self.last_update_s = now_s
        self.updates += 1
        objects = door_objects_in_world(
            truth, self.hinge, self.opening, self.width_m, self.lever_height_m
        )
        for name, (object_type, pose_in_world, extra) in objects.items():
            existing = scene.objects.get(name)
            derived = object_type in DERIVED
            if existing is not None and existing.frozen and not derived:
                continue
            if name == "DoorPanel" and self.miss_m:
                # below the lever: the hand closes on nothing and the lever stays up
                pose_in_world = pin.SE3(
                    pose_in_world.rotation, pose_in_world.translation - [0.0, 0.0, self.miss_m]
                )
            pose = Pose3D.from_se3(pose_in_world)
            scene.put(
                name,
                object_type=object_type,
                parent_frame_name="World",
                pose=pose_record(pose),
                is_established=True,
                history_size=HISTORY_SIZE,
                confidence=1.0,
                last_seen_time=now_s,
                **({"frozen": True} if derived else {}),
                **extra,
            )
        return True
