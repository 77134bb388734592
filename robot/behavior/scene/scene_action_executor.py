"""Executor of the SceneAction node type."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
import pinocchio as pin

from behaviors.fields.replica_role import ReplicaRole
from behaviors.frames.frame_errors import FrameError
from behaviors.frames.pose3d import Pose3D
from behaviors.nodes.scene.scene_action_definition import SceneActionDefinition
from behaviors.nodes.scene.scene_action_state import SceneActionState
from behaviors.scene.scene_object import SceneObject
from lcmtypes import channels, perception_config_t
from robot.behavior.action_executor import ActionExecutor
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.motion.trajectory_tracking import authored_pose, pose_record

COMPOSITE = ("APPROACH_FRAME", "HYBRID_FRAME")
WORLD = "World"


class SceneActionExecutor(ActionExecutor):
    """Changes the behavior scene: objects become frames that later actions are authored in.

    - Composite frames need no perception and are made at once: an APPROACH_FRAME faces from
      frame A toward frame B (yaw only, z up) with its origin ``approachDistance`` short of B at
      A's height; a HYBRID_FRAME has A's position and B's orientation. Sources may themselves be
      composite frames (layering).
    - Perceived objects (YOLO_ONLY, DOOR_PANEL, DOOR_FRAME, APPROACH_TABLE) come from the robot's
      behavior scene, which perception fills: setting one up waits until the scene holds it
      established with at least ``minimumHistorySize`` detections, then puts its frame in the
      frame tree; it fails after ``timeout``.
    - REFRESH_OBJECT re-reads a perceived object's pose, FREEZE_OBJECT / FREEZE_SCENE stop
      detections moving objects, DELETE_OBJECT and CLEAR_SCENE remove objects and their frames,
      CONFIGURE_DETECTION sends the detection model (and class) to perception.
    """

    state: SceneActionState

    def trigger(self, context: ExecutionContext) -> None:
        definition = self.state.definition
        assert isinstance(definition, SceneActionDefinition)
        self.state.object_established = False
        self.state.history_size = 0
        self.state.nominal_execution_duration = 0.0
        action = definition.scene_action_type
        spec = definition.scene_object_definition
        name = self._object_name(definition)
        if action == "SETUP_OBJECT" and spec["objectType"] in COMPOSITE:
            self._put_composite(context, name, spec)
        elif action in ("SETUP_OBJECT", "REFRESH_OBJECT"):
            self.state.nominal_execution_duration = float(definition.timeout) / 3.0
        elif action == "CLEAR_SCENE":
            for item in list(self._scene(context).objects):
                self._remove(context, item)
        elif action == "DELETE_OBJECT":
            self._remove(context, name)
        elif action == "FREEZE_OBJECT":
            self._object(context, name).frozen = True
        elif action == "FREEZE_SCENE":
            for item in self._scene(context).objects.values():
                item.frozen = True
        elif action == "CONFIGURE_DETECTION":
            message = perception_config_t()
            message.model_name = str(spec["yoloModelName"])
            message.class_names = [str(spec["yoloClassName"])] if spec["yoloClassName"] else []
            message.num_classes = len(message.class_names)
            context.command(channels.PERCEPTION_CONFIG, message)

    def update_while_executing(self, context: ExecutionContext) -> ActionOutcome:
        definition = self.state.definition
        assert isinstance(definition, SceneActionDefinition)
        action = definition.scene_action_type
        if not (
            action in ("SETUP_OBJECT", "REFRESH_OBJECT")
            and definition.scene_object_definition["objectType"] not in COMPOSITE
        ):
            return ActionOutcome.SUCCEEDED
        name = self._object_name(definition)
        item = self._scene(context).objects.get(name)
        if item is not None:
            self.state.history_size = int(item.history_size)
        if (
            item is None
            or not item.is_established
            or (item.history_size < definition.minimum_history_size)
        ):
            if context.now_s - self.start_s >= definition.timeout:
                self.state.log(
                    "ERROR",
                    f"no established '{name}' in the behavior scene after "
                    f"{definition.timeout:g} s (is perception running?)",
                    context.now_s,
                )
                return ActionOutcome.FAILED
            return ActionOutcome.RUNNING
        self._put_frame(
            context, name, str(item.parent_frame_name), authored_pose(item.pose).to_se3()
        )
        self.state.object_established = True
        return ActionOutcome.SUCCEEDED

    @staticmethod
    def _object_name(definition: SceneActionDefinition) -> str:
        spec = definition.scene_object_definition
        return str(spec["objectName"] or spec["yoloClassName"])

    @staticmethod
    def _scene(context: ExecutionContext):  # noqa: ANN205 - a SceneReplica
        if context.scene is None:
            raise RuntimeError("this process has no behavior scene")
        return context.scene

    def _object(self, context: ExecutionContext, name: str) -> SceneObject:
        item = self._scene(context).objects.get(name)
        if item is None:
            known = ", ".join(sorted(self._scene(context).objects)) or "none"
            raise KeyError(f"no scene object '{name}'; objects: {known}")
        return item  # type: ignore[no-any-return]

    def _put_composite(self, context: ExecutionContext, name: str, spec: Mapping[str, Any]) -> None:
        if not name:
            raise ValueError("a composite frame needs an objectName")
        a_in_world = context.frames.pose_in_world(str(spec["frameNameA"]))
        b_in_world = context.frames.pose_in_world(str(spec["frameNameB"]))
        if spec["objectType"] == "HYBRID_FRAME":
            frame_in_world = pin.SE3(b_in_world.rotation.copy(), a_in_world.translation.copy())
        else:
            direction = (b_in_world.translation - a_in_world.translation)[:2]
            length = float(np.linalg.norm(direction))
            if length < 1e-6:
                raise FrameError(
                    f"frames '{spec['frameNameA']}' and '{spec['frameNameB']}' "
                    "coincide; an approach frame needs a direction"
                )
            direction /= length
            yaw = math.atan2(direction[1], direction[0])
            origin = np.array(
                [
                    *(b_in_world.translation[:2] - direction * float(spec["approachDistance"])),
                    a_in_world.translation[2],
                ]
            )
            frame_in_world = pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, yaw), origin)
        self._put_frame(context, name, WORLD, frame_in_world)
        scene = context.scene
        if scene is not None and scene.role is ReplicaRole.ROBOT:
            pose = Pose3D.from_se3(frame_in_world)
            scene.put(
                name,
                object_type=spec["objectType"],
                parent_frame_name=WORLD,
                pose=pose_record(pose),
                is_established=True,
            )
        self.state.object_established = True

    @staticmethod
    def _put_frame(context: ExecutionContext, name: str, parent: str, transform: pin.SE3) -> None:
        if context.frames.has(name):
            context.frames.remove(name, recursive=True)
        context.frames.add(name, parent, transform)

    def _remove(self, context: ExecutionContext, name: str) -> None:
        scene = self._scene(context)
        if name in scene.objects:
            scene.remove(name)
        if context.frames.has(name):
            context.frames.remove(name, recursive=True)
