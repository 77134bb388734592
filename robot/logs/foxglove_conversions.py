"""The stack's messages as Foxglove's own schemas, where Foxglove draws them.

Head camera -> RawImage, point cloud -> PointCloud, the estimated state -> FrameTransforms of
every robot link (pinocchio forward kinematics) and of the stack's named robot frames, the
robot's MJCF geometry -> one SceneUpdate whose shapes ride on the link frames, behavior scene
objects and planned footsteps -> SceneUpdates.
"""

from __future__ import annotations

from typing import Any

import mujoco
import numpy as np
import pinocchio as pin
from foxglove.messages import (
    Color,
    CubePrimitive,
    CylinderPrimitive,
    FrameTransform,
    FrameTransforms,
    PackedElementField,
    PackedElementFieldNumericType,
    PointCloud,
    Pose,
    Quaternion,
    RawImage,
    SceneEntity,
    SceneUpdate,
    SpherePrimitive,
    TextPrimitive,
    Timestamp,
    Vector3,
)

from behaviors.frames.pose3d import Pose3D
from behaviors.frames.reference_frame_tree import WORLD_FRAME_NAME
from robot.model.robot_frames import RobotFrames, from_state_message

SOLE_SIZE_M = (0.22, 0.12, 0.01)
LEFT_COLOR = Color(r=0.2, g=0.4, b=1.0, a=0.8)
RIGHT_COLOR = Color(r=1.0, g=0.3, b=0.2, a=0.8)
ROBOT_COLOR = Color(r=0.7, g=0.7, b=0.75, a=1.0)
OBJECT_COLOR = Color(r=0.1, g=0.8, b=0.3, a=0.5)
_BYTES_PER_CHANNEL = {"rgb8": 3, "bgr8": 3, "mono8": 1}


def timestamp(utime: int) -> Timestamp:
    """A Foxglove timestamp from LCM microseconds."""
    return Timestamp(utime // 1_000_000, (utime % 1_000_000) * 1000)


def _vector(values: Any) -> Vector3:
    return Vector3(x=float(values[0]), y=float(values[1]), z=float(values[2]))


def _quaternion(rotation: Any) -> Quaternion:
    quaternion = pin.Quaternion(np.asarray(rotation))
    return Quaternion(x=quaternion.x, y=quaternion.y, z=quaternion.z, w=quaternion.w)


def _pose(translation: Any, rotation: Any) -> Pose:
    return Pose(position=_vector(translation), orientation=_quaternion(rotation))


def _message_pose(pose: Any) -> Pose:
    """An lcmtypes pose3d_t as a Foxglove pose."""
    p, q = pose.position, pose.orientation
    return Pose(
        position=Vector3(x=p.x, y=p.y, z=p.z), orientation=Quaternion(x=q.x, y=q.y, z=q.z, w=q.w)
    )


def raw_image(message: Any) -> RawImage | None:
    """A camera_image_t as a RawImage; None for compressed encodings (jpeg, png)."""
    channels = _BYTES_PER_CHANNEL.get(message.encoding)
    if channels is None:
        return None
    return RawImage(
        timestamp=timestamp(message.utime),
        frame_id=f"{message.camera_name}_optical",
        width=message.width,
        height=message.height,
        encoding=message.encoding,
        step=message.width * channels,
        data=bytes(message.data),
    )


def point_cloud(message: Any) -> PointCloud:
    """A point_cloud_t as a PointCloud of float32 x, y, z (and uint8 red, green, blue)."""
    count = message.num_points
    colored = message.colors_size == 3 * count and count > 0
    dtype = [("x", "<f4"), ("y", "<f4"), ("z", "<f4")]
    if colored:
        dtype += [("red", "u1"), ("green", "u1"), ("blue", "u1"), ("pad", "u1")]
    points = np.zeros(count, dtype=dtype)
    points["x"], points["y"], points["z"] = message.x, message.y, message.z
    fields = [
        PackedElementField(name=name, offset=4 * index, type=PackedElementFieldNumericType.Float32)
        for index, name in enumerate("xyz")
    ]
    if colored:
        rgb = np.frombuffer(bytes(message.colors_rgb), np.uint8).reshape(count, 3)
        points["red"], points["green"], points["blue"] = rgb[:, 0], rgb[:, 1], rgb[:, 2]
        uint8 = PackedElementFieldNumericType.Uint8
        fields += [
            PackedElementField(name=name, offset=12 + index, type=uint8)
            for index, name in enumerate(("red", "green", "blue"))
        ]
    frame = WORLD_FRAME_NAME if message.frame_name.lower() == "world" else message.frame_name
    return PointCloud(
        timestamp=timestamp(message.utime),
        frame_id=frame,
        pose=_pose((0.0, 0.0, 0.0), np.eye(3)),
        point_stride=points.dtype.itemsize,
        fields=fields,
        data=points.tobytes(),
    )


class RobotTransforms:
    """ROBOT_STATE to FrameTransforms: every link body (pinocchio forward kinematics) in World,
    the stack's named frames (Pelvis, Chest, Camera, ...) and the head camera's optical frame.

    Args:
        frames: forward kinematics of the robot.
    """

    def __init__(self, frames: RobotFrames) -> None:
        self.frames = frames
        model = frames.model
        self.bodies = [
            (index, frame.name)
            for index, frame in enumerate(model.frames)
            if frame.type == pin.FrameType.BODY
        ]

    def transforms(self, message: Any) -> FrameTransforms:
        """The transforms of one estimated state."""
        pelvis, joints = from_state_message(message)
        named = self.frames.poses_in_world(pelvis, self.frames.joint_array(joints))
        stamp = timestamp(message.utime)
        result = []
        for index, name in self.bodies:
            placement = self.frames.data.oMf[index]
            result.append(self._transform(stamp, name, placement.translation, placement.rotation))
        for name, pose in named.items():
            result.append(self._transform(stamp, name, pose.translation, pose.rotation))
        return FrameTransforms(transforms=result)

    @staticmethod
    def _transform(stamp: Timestamp, child: str, translation: Any, rotation: Any) -> FrameTransform:
        return FrameTransform(
            timestamp=stamp,
            parent_frame_id=WORLD_FRAME_NAME,
            child_frame_id=child,
            translation=_vector(translation),
            rotation=_quaternion(rotation),
        )


def camera_optical_transform(message: Any) -> FrameTransforms:
    """The optical frame of a camera image (its camera_pose in World), for the image's frame."""
    p, q = message.camera_pose.position, message.camera_pose.orientation
    return FrameTransforms(
        transforms=[
            FrameTransform(
                timestamp=timestamp(message.utime),
                parent_frame_id=WORLD_FRAME_NAME,
                child_frame_id=f"{message.camera_name}_optical",
                translation=Vector3(x=p.x, y=p.y, z=p.z),
                rotation=Quaternion(x=q.x, y=q.y, z=q.z, w=q.w),
            )
        ]
    )


def robot_geometry(model_path: str, utime: int) -> SceneUpdate:
    """The robot's MJCF geoms as shapes in their link frames (frame-locked, forever)."""
    model = mujoco.MjModel.from_xml_path(model_path)
    shapes: dict[str, dict[str, list[Any]]] = {}
    for geom in range(model.ngeom):
        body = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, model.geom_bodyid[geom])
        if model.geom_bodyid[geom] == 0 or body is None:
            continue  # the world body: floor and scenery are not the robot
        of_body = shapes.setdefault(body, {"cubes": [], "spheres": [], "cylinders": []})
        rotation = np.zeros(9)
        mujoco.mju_quat2Mat(rotation, model.geom_quat[geom])
        pose = _pose(model.geom_pos[geom], rotation.reshape(3, 3))
        size = model.geom_size[geom]
        kind = model.geom_type[geom]
        if kind == mujoco.mjtGeom.mjGEOM_BOX:
            extent = Vector3(x=2 * size[0], y=2 * size[1], z=2 * size[2])
            of_body["cubes"].append(CubePrimitive(pose=pose, size=extent, color=ROBOT_COLOR))
        elif kind == mujoco.mjtGeom.mjGEOM_SPHERE:
            extent = Vector3(x=2 * size[0], y=2 * size[0], z=2 * size[0])
            of_body["spheres"].append(SpherePrimitive(pose=pose, size=extent, color=ROBOT_COLOR))
        elif kind in (mujoco.mjtGeom.mjGEOM_CYLINDER, mujoco.mjtGeom.mjGEOM_CAPSULE):
            length = 2 * size[1] + (2 * size[0] if kind == mujoco.mjtGeom.mjGEOM_CAPSULE else 0)
            extent = Vector3(x=2 * size[0], y=2 * size[0], z=length)
            of_body["cylinders"].append(CylinderPrimitive(
                pose=pose, size=extent, bottom_scale=1.0, top_scale=1.0, color=ROBOT_COLOR
            ))
    return SceneUpdate(entities=[
        SceneEntity(
            timestamp=timestamp(utime), frame_id=body, id=f"robot/{body}", frame_locked=True,
            cubes=of_body["cubes"], spheres=of_body["spheres"], cylinders=of_body["cylinders"],
        )
        for body, of_body in shapes.items()
    ])


def scene_objects(message: Any) -> SceneUpdate:
    """A behavior_scene_t (the robot's) as one axis-aligned marker and label per object."""
    entities = []
    for item in message.objects:
        pose = Pose3D(
            item.pose.x, item.pose.y, item.pose.z,
            item.pose.yaw_in_degrees, item.pose.pitch_in_degrees, item.pose.roll_in_degrees,
        ).to_se3()
        marker_pose = _pose(pose.translation, pose.rotation)
        established = " established" if item.is_established else ""
        label = f"{item.name} [{item.object_type}]{established}"
        entities.append(SceneEntity(
            timestamp=timestamp(message.utime),
            frame_id=item.parent_frame_name or WORLD_FRAME_NAME,
            id=f"scene/{item.name}",
            lifetime=None,
            cubes=[CubePrimitive(pose=marker_pose, size=Vector3(x=0.1, y=0.1, z=0.1),
                                 color=OBJECT_COLOR)],
            texts=[TextPrimitive(pose=marker_pose, billboard=True, font_size=14.0,
                                 scale_invariant=True, color=OBJECT_COLOR, text=label)],
        ))
    return SceneUpdate(entities=entities)


def footsteps(message: Any) -> SceneUpdate:
    """A footstep_list_t as one sole-sized box per planned step, blue left and red right."""
    cubes = [
        CubePrimitive(
            pose=_message_pose(step.sole_pose),
            size=Vector3(x=SOLE_SIZE_M[0], y=SOLE_SIZE_M[1], z=SOLE_SIZE_M[2]),
            color=LEFT_COLOR if step.side == 0 else RIGHT_COLOR,
        )
        for step in message.footsteps
    ]
    return SceneUpdate(entities=[SceneEntity(
        timestamp=timestamp(message.utime), frame_id=WORLD_FRAME_NAME, id="footsteps",
        cubes=cubes,
    )])

