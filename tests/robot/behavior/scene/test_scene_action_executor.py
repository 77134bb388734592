"""SceneAction executor: composite frames, perceived objects from the scene, and scene edits."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from behaviors.fields.replica_role import ReplicaRole
from behaviors.nodes.scene.scene_action_definition import SceneActionDefinition
from behaviors.nodes.scene.scene_action_state import SceneActionState
from behaviors.nodes.scene.scene_object_definition import SCENE_OBJECT
from behaviors.sync.scene_replica import SceneReplica
from behaviors.sync.tree_replica import TreeReplica
from lcmtypes import channels
from robot.behavior.action_outcome import ActionOutcome
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.scene.scene_action_executor import SceneActionExecutor


def make(action: str, **object_fields: object) -> SceneActionExecutor:
    definition = SceneActionDefinition(
        name="scene action",
        scene_action_type=action,
        scene_object_definition=SCENE_OBJECT.default(**object_fields),
        timeout=2.0,
        minimum_history_size=3,
    )
    return SceneActionExecutor(SceneActionState(definition, 1))


@pytest.fixture
def context() -> ExecutionContext:
    context = ExecutionContext(scene=SceneReplica(TreeReplica(ReplicaRole.ROBOT)))
    context.frames.add("MidFeetZUp", "World", pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.0])))
    context.frames.add(
        "door_panel",
        "World",
        pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, math.pi), np.array([3.0, 4.0, 1.0])),
    )
    return context


def run(
    executor: SceneActionExecutor, context: ExecutionContext, seconds: float = 0.0
) -> ActionOutcome:
    executor.start(context)
    outcome = executor.step(context)
    while outcome is ActionOutcome.RUNNING and context.now_s < seconds:
        context.now_s += 0.1
        outcome = executor.step(context)
    return outcome


def test_an_approach_frame_faces_b_and_stops_short_of_it(context: ExecutionContext) -> None:
    executor = make(
        "SETUP_OBJECT",
        objectType="APPROACH_FRAME",
        objectName="Approach",
        frameNameA="MidFeetZUp",
        frameNameB="door_panel",
        approachDistance=1.0,
    )
    assert run(executor, context) is ActionOutcome.SUCCEEDED
    frame = context.frames.pose_in_world("Approach")
    np.testing.assert_allclose(frame.translation, [3.0 - 0.6, 4.0 - 0.8, 0.0], atol=1e-9)
    yaw = pin.rpy.matrixToRpy(frame.rotation)[2]
    assert yaw == pytest.approx(math.atan2(4.0, 3.0))
    assert context.scene.objects["Approach"].is_established


def test_a_hybrid_frame_takes_position_of_a_and_orientation_of_b(context: ExecutionContext) -> None:
    executor = make(
        "SETUP_OBJECT",
        objectType="HYBRID_FRAME",
        objectName="Hybrid",
        frameNameA="MidFeetZUp",
        frameNameB="door_panel",
    )
    run(executor, context)
    frame = context.frames.pose_in_world("Hybrid")
    np.testing.assert_allclose(frame.translation, [0.0, 0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(frame.rotation, context.frames.pose_in_world("door_panel").rotation)


def test_composite_frames_layer(context: ExecutionContext) -> None:
    run(
        make(
            "SETUP_OBJECT",
            objectType="HYBRID_FRAME",
            objectName="Hybrid",
            frameNameA="door_panel",
            frameNameB="MidFeetZUp",
        ),
        context,
    )
    layered = make(
        "SETUP_OBJECT",
        objectType="APPROACH_FRAME",
        objectName="Stance",
        frameNameA="MidFeetZUp",
        frameNameB="Hybrid",
        approachDistance=0.5,
    )
    assert run(layered, context) is ActionOutcome.SUCCEEDED
    assert context.frames.has("Stance")


def test_an_unknown_source_frame_raises_with_its_name(context: ExecutionContext) -> None:
    executor = make(
        "SETUP_OBJECT",
        objectType="APPROACH_FRAME",
        objectName="X",
        frameNameA="MidFeetZUp",
        frameNameB="door_pnael",
    )
    with pytest.raises(ValueError, match="door_pnael"):
        executor.start(context)


def test_a_perceived_object_is_set_up_once_the_scene_has_it_established(
    context: ExecutionContext,
) -> None:
    executor = make(
        "SETUP_OBJECT", objectType="YOLO_ONLY", objectName="lever", yoloClassName="door_lever"
    )
    executor.start(context)
    assert executor.step(context) is ActionOutcome.RUNNING
    context.scene.put(
        "lever",
        is_established=True,
        history_size=5,
        pose={
            "x": 1.0,
            "y": 2.0,
            "z": 1.0,
            "yawInDegrees": 90.0,
            "pitchInDegrees": 0.0,
            "rollInDegrees": 0.0,
        },
    )
    context.now_s = 0.5
    assert executor.step(context) is ActionOutcome.SUCCEEDED
    np.testing.assert_allclose(context.frames.pose_in_world("lever").translation, [1, 2, 1])


def test_a_perceived_object_that_never_appears_fails_after_the_timeout(
    context: ExecutionContext,
) -> None:
    executor = make(
        "SETUP_OBJECT",
        objectType="DOOR_PANEL",
        objectName="DoorPanel",
        frameNameA="door_lever",
        frameNameB="door_panel",
    )
    assert run(executor, context, seconds=5.0) is ActionOutcome.FAILED
    message = executor.state.recent_log_messages[-1]["message"]
    assert message.startswith("'DoorPanel' not perceived after 2 s: no established 'door_lever'")
    assert "is bin/perception running?" in message
    assert context.now_s >= 2.0


def test_clear_scene_removes_objects_and_their_frames(context: ExecutionContext) -> None:
    run(
        make(
            "SETUP_OBJECT",
            objectType="HYBRID_FRAME",
            objectName="Hybrid",
            frameNameA="MidFeetZUp",
            frameNameB="door_panel",
        ),
        context,
    )
    assert run(make("CLEAR_SCENE"), context) is ActionOutcome.SUCCEEDED
    assert context.scene.objects == {} and not context.frames.has("Hybrid")


def test_freeze_marks_the_object_frozen(context: ExecutionContext) -> None:
    context.scene.put("cup")
    run(make("FREEZE_OBJECT", objectName="cup"), context)
    assert context.scene.objects["cup"].frozen


def test_configure_detection_commands_perception_except_in_preview(
    context: ExecutionContext,
) -> None:
    run(make("CONFIGURE_DETECTION", yoloModelName="sim_segmentation", yoloClassName="cup"), context)
    assert [(channel, message.model_name) for channel, message in context.outbox] == [
        (channels.PERCEPTION_CONFIG, "sim_segmentation")
    ]
    context.outbox.clear()
    context.preview = True
    run(make("CONFIGURE_DETECTION", yoloModelName="sim_segmentation"), context)
    assert context.outbox == []
