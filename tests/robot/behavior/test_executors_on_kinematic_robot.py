"""Every motion and scene executor run on the kinematic robot, checked against where it ended.

Each test hosts a small tree on ``KinematicSession`` (the kinematic robot and the behavior host
on one memq:// LCM, in lockstep robot time) and compares the robot's own state, not the
executor's report, with the target.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from behaviors.nodes.base.common_values import POSE
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.nodes.motion.footstep import FOOTSTEP
from behaviors.nodes.scene.scene_object_definition import SCENE_OBJECT
from behaviors.registry.node_registry import by_json_type
from lcmtypes import ai2r_command_t, ai2r_status_t, channels
from robot.behavior.motion.mimic_recording import MimicRecorder, MimicRecording
from robot.demo.kinematic_session import KinematicSession
from robot.model.robot_description import load_robot_description

DESCRIPTION = load_robot_description()
POSITION_TOLERANCE_M = 0.01
ANGLE_TOLERANCE_DEG = 1.0
JOINT_TOLERANCE_RAD = math.radians(1.0)


def node(kind: str, name: str, *children: NodeDefinition, **fields: object) -> NodeDefinition:
    definition = by_json_type(kind + "Definition").definition_class(name=name, **fields)
    definition.children.extend(children)
    return definition


def run(
    *leaves: NodeDefinition,
    limit_s: float = 30.0,
    setup: Callable[[KinematicSession], None] | None = None,
) -> KinematicSession:
    session = KinematicSession(node("ActionSequence", "test", *leaves))
    if setup is not None:
        setup(session)
    session.run(limit_s)
    return session


def assert_succeeded(session: KinematicSession) -> None:
    assert session.executor is not None
    assert session.succeeded, session.failures()


def joints(session: KinematicSession, group: str) -> np.ndarray:
    return session.robot.joint_positions[list(DESCRIPTION.joint_indices(group))]


def angle_deg(a: pin.SE3, b: pin.SE3) -> float:
    return math.degrees(float(np.linalg.norm(pin.log3(a.rotation.T @ b.rotation))))


def assert_pose_near(
    actual: pin.SE3,
    expected: pin.SE3,
    linear_m: float = POSITION_TOLERANCE_M,
    angular_deg: float = ANGLE_TOLERANCE_DEG,
) -> None:
    distance = float(np.linalg.norm(actual.translation - expected.translation))
    assert distance < linear_m, (actual.translation, expected.translation)
    assert angle_deg(actual, expected) < angular_deg


def yawed(yaw_deg: float, x: float = 0.0, y: float = 0.0, z: float = 0.0) -> pin.SE3:
    return pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, math.radians(yaw_deg)), np.array([x, y, z]))


def start_pose(name: str) -> pin.SE3:
    """A robot frame at the start of every session (standing at the origin, facing +x)."""
    return KinematicSession(node("ActionSequence", "idle")).robot.frame_pose_in_world(name)


# ----------------------------------------------------------------------------- walking


@pytest.mark.slow
def test_walk_to_a_goal_frame_ends_within_a_centimetre_and_a_degree() -> None:
    goal = POSE.default(x=0.8, y=0.3, yawInDegrees=30.0)
    session = run(node("WalkAction", "walk", goal_pose=goal, parent_frame_name="MidFeetZUp"))
    assert_succeeded(session)
    assert_pose_near(session.robot.frame_pose_in_world("MidFeetZUp"), yawed(30.0, 0.8, 0.3))


def test_walk_with_manual_footsteps_puts_each_sole_where_authored() -> None:
    left_y = float(start_pose("LeftSole").translation[1])
    right_y = float(start_pose("RightSole").translation[1])
    steps = (
        FOOTSTEP.default(side="LEFT", x=0.25, y=left_y),
        FOOTSTEP.default(side="RIGHT", x=0.25, y=right_y),
    )
    session = run(
        node(
            "WalkAction",
            "steps",
            mode="MANUAL_FOOTSTEPS",
            footsteps=steps,
            parent_frame_name="MidFeetZUp",
        )
    )
    assert_succeeded(session)
    assert_pose_near(session.robot.frame_pose_in_world("LeftSole"), yawed(0.0, 0.25, left_y))
    assert_pose_near(session.robot.frame_pose_in_world("RightSole"), yawed(0.0, 0.25, right_y))


# ----------------------------------------------------------------------------- arms


def test_arm_preset_reaches_the_preset_joint_angles() -> None:
    session = run(node("ArmAction", "wave", side="RIGHT", preset="WAVE", trajectory_duration=1.0))
    assert_succeeded(session)
    expected = DESCRIPTION.arm_preset("WAVE", "RIGHT")
    assert np.max(np.abs(joints(session, "right_arm") - expected)) < JOINT_TOLERANCE_RAD


def test_arm_joint_angles_are_reached() -> None:
    angles_deg = (-30.0, 20.0, 10.0, 60.0, 0.0, 15.0, -15.0)
    session = run(
        node(
            "ArmAction",
            "joints",
            mode="JOINT_ANGLES",
            joint_angles_in_degrees=angles_deg,
            trajectory_duration=1.0,
        )
    )
    assert_succeeded(session)
    expected = np.radians(angles_deg)
    assert np.max(np.abs(joints(session, "left_arm") - expected)) < JOINT_TOLERANCE_RAD


def _palm_target_in_chest(offset_m: tuple[float, float, float]) -> pin.SE3:
    """The starting left palm in the chest frame, moved by ``offset_m`` (rounded as authored)."""
    palm_in_chest = start_pose("Chest").actInv(start_pose("LeftPalm"))
    target = pin.SE3(palm_in_chest.rotation, palm_in_chest.translation + np.array(offset_m))
    x, y, z = (round(float(v), 3) for v in target.translation)
    yaw, pitch, roll = (
        round(math.degrees(float(v)), 3) for v in pin.rpy.matrixToRpy(target.rotation)[::-1]
    )
    return pin.SE3(
        pin.rpy.rpyToMatrix(math.radians(roll), math.radians(pitch), math.radians(yaw)),
        np.array([x, y, z]),
    )


def _pose_record(pose: pin.SE3) -> object:
    roll, pitch, yaw = (math.degrees(float(v)) for v in pin.rpy.matrixToRpy(pose.rotation))
    x, y, z = (float(v) for v in pose.translation)
    return POSE.default(x=x, y=y, z=z, yawInDegrees=yaw, pitchInDegrees=pitch, rollInDegrees=roll)


def test_arm_palm_pose_in_a_frame_is_reached_within_a_centimetre() -> None:
    target_in_chest = _palm_target_in_chest((0.08, -0.05, 0.1))
    session = run(
        node(
            "ArmAction",
            "reach",
            mode="HAND_POSE",
            palm_parent_frame_name="Chest",
            palm_pose=_pose_record(target_in_chest),
            trajectory_duration=1.5,
        )
    )
    assert_succeeded(session)
    chest = session.robot.frame_pose_in_world("Chest")
    assert_pose_near(
        session.robot.frame_pose_in_world("LeftPalm"), chest * target_in_chest, angular_deg=3.0
    )


def test_an_unreachable_palm_pose_fails_clearly_and_execution_goes_on() -> None:
    session = run(
        node(
            "FallbackNode",
            "reach or tuck",
            node(
                "ArmAction",
                "too far",
                mode="HAND_POSE",
                palm_parent_frame_name="Chest",
                palm_pose=POSE.default(x=2.0),
                trajectory_duration=1.0,
            ),
            node("ArmAction", "tuck", preset="TUCKED", trajectory_duration=1.0),
        )
    )
    assert_succeeded(session)  # the fallback caught it and the catch ran on
    executor = session.executor
    assert executor is not None
    too_far = next(leaf for leaf in executor.leaves if leaf.name == "too far")
    assert too_far.has_failed
    message = too_far.recent_log_messages[-1]["message"]
    assert message.startswith(
        "the controller refused or dropped command 1 on task 'left_arm' before finishing "
        "(out of reach?); the robot is 1"
    ), message
    expected = DESCRIPTION.arm_preset("TUCKED", "LEFT")
    assert np.max(np.abs(joints(session, "left_arm") - expected)) < JOINT_TOLERANCE_RAD
    assert session.robot.rejected_count >= 1


def test_screw_primitive_moves_the_palm_along_its_axis() -> None:
    chest = start_pose("Chest")
    palm = start_pose("LeftPalm")
    palm_in_chest = chest.actInv(palm)
    axis = POSE.default(
        x=round(float(palm_in_chest.translation[0]), 3),
        y=round(float(palm_in_chest.translation[1]), 3),
        z=round(float(palm_in_chest.translation[2]), 3),
    )
    session = run(
        node(
            "ScrewPrimitiveAction",
            "slide",
            object_frame_name="Chest",
            screw_axis_pose=axis,
            translation=0.06,
            rotation_in_degrees=10.0,
        )
    )
    assert_succeeded(session)
    chest_rotation = chest.rotation  # the chest does not move: the axis is where it started
    expected_position = palm.translation + chest_rotation[:, 0] * 0.06
    spin = chest_rotation @ pin.rpy.rpyToMatrix(math.radians(10.0), 0.0, 0.0) @ chest_rotation.T
    expected = pin.SE3(spin @ palm.rotation, expected_position)
    axis_offset = np.array([axis["x"], axis["y"], axis["z"]]) - palm_in_chest.translation
    assert np.linalg.norm(axis_offset) < 1e-3
    assert_pose_near(session.robot.frame_pose_in_world("LeftPalm"), expected, angular_deg=3.0)


# ----------------------------------------------------------------------------- head and body


def test_neck_reaches_its_yaw_and_pitch() -> None:
    session = run(
        node(
            "NeckAction",
            "look",
            yaw_in_degrees=25.0,
            pitch_in_degrees=15.0,
            trajectory_duration=1.0,
        )
    )
    assert_succeeded(session)
    yaw, pitch = joints(session, "neck")
    assert math.degrees(yaw) == pytest.approx(25.0, abs=1.0)
    assert math.degrees(pitch) == pytest.approx(15.0, abs=1.0)


def test_spine_joint_angles_are_reached() -> None:
    session = run(
        node(
            "SpineAction",
            "twist",
            joint_angles_in_degrees=(20.0, 10.0, -5.0),
            trajectory_duration=1.0,
        )
    )
    assert_succeeded(session)
    assert np.degrees(joints(session, "spine")) == pytest.approx((20.0, 10.0, -5.0), abs=1.0)


def test_spine_chest_orientation_in_a_frame_is_reached() -> None:
    session = run(
        node(
            "SpineAction",
            "lean",
            mode="CHEST_POSE",
            chest_parent_frame_name="PelvisZUp",
            chest_pose=POSE.default(yawInDegrees=15.0, pitchInDegrees=10.0),
            trajectory_duration=1.0,
        )
    )
    assert_succeeded(session)
    pelvis = session.robot.frame_pose_in_world("PelvisZUp")
    chest_in_pelvis = pelvis.actInv(session.robot.frame_pose_in_world("Chest"))
    expected = pin.rpy.rpyToMatrix(0.0, math.radians(10.0), math.radians(15.0))
    assert angle_deg(chest_in_pelvis, pin.SE3(expected, np.zeros(3))) < ANGLE_TOLERANCE_DEG


def test_pelvis_pose_in_the_mid_feet_frame_is_reached() -> None:
    pelvis_in_feet = start_pose("MidFeetZUp").actInv(start_pose("Pelvis"))
    height = round(float(pelvis_in_feet.translation[2]) - 0.08, 3)
    session = run(
        node(
            "PelvisAction",
            "crouch",
            parent_frame_name="MidFeetZUp",
            pelvis_pose=POSE.default(x=0.03, z=height, yawInDegrees=10.0),
            trajectory_duration=1.0,
        )
    )
    assert_succeeded(session)
    feet = session.robot.frame_pose_in_world("MidFeetZUp")
    assert_pose_near(
        session.robot.frame_pose_in_world("Pelvis"), feet * yawed(10.0, 0.03, z=height)
    )


def test_leg_puts_the_foot_where_authored() -> None:
    sole = start_pose("MidFeetZUp").actInv(start_pose("LeftSole"))
    y = round(float(sole.translation[1]), 3)
    session = run(
        node(
            "LegAction",
            "lift",
            side="LEFT",
            parent_frame_name="MidFeetZUp",
            foot_pose=POSE.default(x=0.1, y=y, z=0.1),
            trajectory_duration=1.0,
        )
    )
    assert_succeeded(session)
    assert_pose_near(session.robot.frame_pose_in_world("LeftSole"), yawed(0.0, 0.1, y, 0.1))


# ----------------------------------------------------------------------------- hands


def test_ability_hand_joint_targets_are_reached() -> None:
    targets_deg = (40.0, 50.0, 60.0, 30.0, 20.0, -45.0)
    session = run(
        node(
            "AbilityHandAction",
            "grip",
            mode="JOINT_TARGETS",
            joint_targets_in_degrees=targets_deg,
            tolerance_in_degrees=1.0,
        )
    )
    assert_succeeded(session)  # done once every actuator is within the node's tolerance
    assert np.degrees(joints(session, "left_hand")) == pytest.approx(targets_deg, abs=1.0)


def test_ez_gripper_opens_to_its_aperture() -> None:
    session = run(node("EZGripperAction", "open", aperture=0.06, force_limit=20.0))
    assert_succeeded(session)
    fingers = joints(session, "right_gripper")
    # each finger slides half the opening beyond the closed pads
    assert np.abs(fingers) == pytest.approx([0.02, 0.02], abs=1e-3)


def test_wait_lasts_its_robot_time() -> None:
    session = run(node("WaitAction", "pause", wait_duration=1.5))
    assert_succeeded(session)
    assert 1.5 <= session.elapsed_s < 1.5 + 0.2


# ----------------------------------------------------------------------------- mimic


def _record_wave(path: Path) -> MimicRecording:
    """Record the robot waving, sampled every behavior tick, as bin/mimic-record does."""
    session = KinematicSession(
        node(
            "ActionSequence",
            "record",
            node("ArmAction", "wave", side="RIGHT", preset="WAVE", trajectory_duration=1.0),
        )
    )
    recorder = MimicRecorder()
    while not session.done:
        session.step()
        context = session.host.context  # what the host decoded from ROBOT_STATE
        recorder.add(
            context.now_s,
            context.joint_positions,
            context.frames.pose_in_world("Pelvis"),
            context.frames.pose_in_world("MidFeetZUp"),
        )
    assert_succeeded(session)
    recording = recorder.recording()
    recording.save(path)
    return recording


def test_mimic_replays_a_recording_made_with_the_recorder(tmp_path: Path) -> None:
    path = tmp_path / "wave.json"
    recording = _record_wave(path)
    session = run(node("MimicAction", "replay", trajectory_file=str(path)))
    assert_succeeded(session)
    final = dict(zip(recording.joint_names, recording.positions_rad[-1]))
    actual = dict(zip(DESCRIPTION.joint_names, session.robot.joint_positions))
    assert max(abs(actual[name] - value) for name, value in final.items()) < JOINT_TOLERANCE_RAD
    wave = DESCRIPTION.arm_preset("WAVE", "RIGHT")
    assert np.max(np.abs(joints(session, "right_arm") - wave)) < JOINT_TOLERANCE_RAD


def test_mimic_of_a_missing_file_fails_naming_it(tmp_path: Path) -> None:
    session = run(node("MimicAction", "replay", trajectory_file=str(tmp_path / "nope.json")))
    executor = session.executor
    assert executor is not None and not session.succeeded
    [leaf] = executor.leaves
    assert leaf.has_failed and "nope.json" in leaf.recent_log_messages[-1]["message"]


# ----------------------------------------------------------------------------- scene


def _perceive(name: str, parent: str, pose: pin.SE3, **status: object) -> Callable[..., None]:
    def setup(session: KinematicSession) -> None:
        session.host.scene.put(
            name,
            parent_frame_name=parent,
            pose=_pose_record(pose),
            is_established=True,
            history_size=10,
            confidence=0.9,
            **status,
        )

    return setup


def test_scene_action_puts_a_perceived_object_s_frame_in_the_tree() -> None:
    cup = {**SCENE_OBJECT.default(), "objectName": "Cup"}
    cup_in_world = yawed(45.0, 1.2, -0.4, 0.8)
    session = run(
        node("SceneAction", "find cup", scene_object_definition=cup),
        setup=_perceive("Cup", "World", cup_in_world, object_type="YOLO_ONLY"),
    )
    assert_succeeded(session)
    assert_pose_near(
        session.host.context.frames.pose_in_world("Cup"),
        cup_in_world,
        linear_m=1e-3,
        angular_deg=0.1,
    )


def test_scene_action_without_perception_fails_and_says_why() -> None:
    cup = {**SCENE_OBJECT.default(), "objectName": "Cup"}
    session = run(node("SceneAction", "find cup", scene_object_definition=cup, timeout=0.5))
    executor = session.executor
    assert executor is not None and not session.succeeded
    assert executor.leaves[0].recent_log_messages[-1]["message"] == (
        "'Cup' not perceived after 0.5 s: no established 'Cup' in the behavior scene; "
        "no DETECTIONS have arrived from perception (is bin/perception running?)"
    )


def test_door_traversal_walks_the_branch_of_a_synthetic_door() -> None:
    door_in_world = yawed(180.0, 1.5, 0.2)  # facing the robot, 1.5 m ahead
    frame = {**SCENE_OBJECT.default(), "objectType": "DOOR_FRAME", "objectName": "DoorFrame"}

    def branch(name: str, x: float) -> NodeDefinition:
        return node(
            "ActionSequence",
            name,
            node(
                "WalkAction",
                f"approach {name}",
                parent_frame_name="DoorFrame",
                goal_pose=POSE.default(x=x, yawInDegrees=180.0),
            ),
        )

    session = run(
        node("SceneAction", "find door", scene_object_definition=frame),
        node(
            "DoorTraversal",
            "traverse",
            branch("door/LeftPushDoor.json", 0.9),
            branch("door/LeftPullDoor.json", 0.8),
            branch("door/RightPushDoor.json", 0.7),
            branch("door/RightPullDoor.json", 0.6),
        ),
        limit_s=60.0,
        setup=_perceive(
            "DoorFrame",
            "World",
            door_in_world,
            object_type="DOOR_FRAME",
            door_type="RIGHT_PULL",
            open_angle_in_degrees=0.0,
            frozen=True,  # taken as given: a scene action derives an unfrozen one from the cloud
        ),
    )
    assert_succeeded(session)
    assert session.executor is not None
    started = [path for _, event, path in session.host.progress if event == "started"]
    assert len(started) == 2 and started[0].endswith("/find door")
    assert started[1].endswith("/approach door/RightPullDoor.json")
    expected = door_in_world * yawed(180.0, 0.6)
    assert_pose_near(session.robot.frame_pose_in_world("MidFeetZUp"), expected)


# ----------------------------------------------------------------------------- AI2R over LCM


def test_ai2r_runs_a_requested_behavior_over_lcm_and_reports_it() -> None:
    root = node(
        "AI2RNode",
        "reasoning",
        node(
            "ActionSequence",
            "Look",
            node("CheckpointNode", "Look start"),
            node("NeckAction", "look left", yaw_in_degrees=30.0, trajectory_duration=0.5),
        ),
        node(
            "ActionSequence",
            "Wave",
            node("CheckpointNode", "Wave start"),
            node("ArmAction", "wave", side="RIGHT", preset="WAVE", trajectory_duration=0.5),
        ),
    )
    session = KinematicSession(root, automatic=False)
    statuses: list[ai2r_status_t] = []
    session.lc.subscribe(
        channels.AI2R_STATUS, lambda _, data: statuses.append(ai2r_status_t.decode(data))
    )
    session.step()
    request = ai2r_command_t()
    request.request_id = 9
    request.targets = ["Wave"]
    request.num_targets = 1
    session.lc.publish(channels.AI2R_COMMAND, request.encode())
    session.lc.publish(channels.AI2R_COMMAND, b"not a command")
    for _ in range(90):
        session.step()
    assert statuses and statuses[-1].available_behaviors == ["Look", "Wave"]
    assert statuses[-1].last_request_id == 9 and statuses[-1].last_request_accepted
    assert session.host.ai2r_inbox.dropped == 1
    wave = DESCRIPTION.arm_preset("WAVE", "RIGHT")
    assert np.max(np.abs(joints(session, "right_arm") - wave)) < JOINT_TOLERANCE_RAD
    assert abs(joints(session, "neck")[0]) < JOINT_TOLERANCE_RAD  # Look never ran
    assert session.executor is not None and session.executor.finished  # Wave is the last
    assert statuses[-1].behavior_in_progress == ""
