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
from robot.behavior.scene.perceived_objects import (
    NotPerceivedYet,
    PerceivedObject,
    approach_table,
    door_frame,
    door_panel,
)
from robot.scene.detection_scene_writer import pose_record

COMPOSITE = ("APPROACH_FRAME", "HYBRID_FRAME")
WORLD = "World"
# perception's newest detections older than this mean it is not running [s]
PERCEPTION_SILENT_S = 1.0


class SceneActionExecutor(ActionExecutor[SceneActionState]):
    """Changes the behavior scene: objects become frames that later actions are authored in.

    - Composite frames need no perception and are made at once: an APPROACH_FRAME faces from
      frame A toward frame B (yaw only, z up) with its origin ``approachDistance`` short of B at
      A's height; a HYBRID_FRAME has A's position and B's orientation. Sources may themselves be
      composite frames (layering).
    - Perceived objects come from the robot's behavior scene, which perception fills. A
      YOLO_ONLY object waits until the scene holds it established with at least
      ``minimumHistorySize`` detections. Derived objects (``perceived_objects``) wait for their
      sources: a DOOR_PANEL for the mechanism (frameNameA) and panel (frameNameB) detections, a
      DOOR_FRAME for the door panel object (frameNameA) and a point cloud newer than the action's
      start, an APPROACH_TABLE for such a cloud; the action then writes the object into the scene.
      Until its sources are there, SETUP_OBJECT takes an established object of that name and
      type the scene already holds (REFRESH_OBJECT always perceives anew).
      Either way the object's frame goes into the frame tree, where composite frames can layer
      on it; a frozen object keeps the pose it has. After ``timeout`` the action fails with what
      was missing, and whether perception is running at all.
    - REFRESH_OBJECT re-reads a perceived object's pose, FREEZE_OBJECT / FREEZE_SCENE stop
      detections moving objects, DELETE_OBJECT and CLEAR_SCENE remove objects and their frames,
      CONFIGURE_DETECTION sends the detection model (and class) to perception.
    """

    def trigger(self, context: ExecutionContext) -> None:
        definition = self.state.definition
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
        action = definition.scene_action_type
        spec = definition.scene_object_definition
        object_type = str(spec["objectType"])
        if action not in ("SETUP_OBJECT", "REFRESH_OBJECT") or object_type in COMPOSITE:
            return ActionOutcome.SUCCEEDED
        name = self._object_name(definition)
        scene = self._scene(context)
        try:
            existing = scene.objects.get(name)
            if existing is not None:
                self.state.history_size = int(existing.history_size)
            if object_type != "YOLO_ONLY" and not (existing is not None and existing.frozen):
                try:
                    perceived = self._perceive(context, object_type, spec)
                except NotPerceivedYet:
                    # setting up an object the scene already holds (made by another action or
                    # given by an operator) takes it as it is; a refresh must perceive it anew
                    if not (
                        action == "SETUP_OBJECT"
                        and existing is not None
                        and existing.is_established
                        and existing.object_type == object_type
                    ):
                        raise
                    perceived = None
            else:
                perceived = None
            if perceived is None:
                if existing is None or not existing.is_established:
                    raise NotPerceivedYet(f"no established '{name}' in the behavior scene")
                if existing.history_size < definition.minimum_history_size:
                    raise NotPerceivedYet(
                        f"'{name}' has {existing.history_size} detections, fewer than "
                        f"{definition.minimum_history_size}"
                    )
                parent = str(existing.parent_frame_name)
                pose = Pose3D.from_record(existing.pose).to_se3()
            else:
                pose_in_world = Pose3D.from_se3(perceived.pose_in_world)
                scene.put(
                    name,
                    object_type=object_type,
                    parent_frame_name=WORLD,
                    pose=pose_record(pose_in_world),
                    is_established=True,
                    **perceived.status,
                )
                self.state.history_size = int(perceived.status.get("history_size", 1))
                parent, pose = WORLD, perceived.pose_in_world
        except NotPerceivedYet as reason:
            if context.now_s - self.start_s >= definition.timeout:
                self.state.log(
                    "ERROR",
                    f"'{name}' not perceived after {definition.timeout:g} s: {reason}; "
                    f"{_perception_health(context)}",
                    context.now_s,
                )
                return ActionOutcome.FAILED
            return ActionOutcome.RUNNING
        self._put_frame(context, name, parent, pose)
        self.state.object_established = True
        return ActionOutcome.SUCCEEDED

    def _perceive(
        self, context: ExecutionContext, object_type: str, spec: Mapping[str, Any]
    ) -> PerceivedObject:
        definition = self.state.definition
        if object_type == "DOOR_PANEL":
            return door_panel(context, spec, int(definition.minimum_history_size))
        if object_type == "DOOR_FRAME":
            return door_frame(context, spec, self.start_s)
        return approach_table(context, spec, self.start_s)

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
            scene.put(
                name,
                object_type=spec["objectType"],
                parent_frame_name=WORLD,
                pose=pose_record(Pose3D.from_se3(frame_in_world)),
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


def _perception_health(context: ExecutionContext) -> str:
    last_s = context.last_detections_time_s
    if last_s is None:
        return "no DETECTIONS have arrived from perception (is bin/perception running?)"
    age_s = context.now_s - last_s
    if age_s > PERCEPTION_SILENT_S:
        return f"perception's newest DETECTIONS are {age_s:.1f} s old (is bin/perception running?)"
    return "perception is running"
