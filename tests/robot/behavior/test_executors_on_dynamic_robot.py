"""Motion executors run on the dynamic stack, checked against the simulator's ground truth.

Each test hosts a small tree on ``DynamicSession`` (the MuJoCo sim, the state estimator, the
whole-body controller and the behavior host on one memq:// LCM, in lockstep) and compares where
the simulated robot really is (its true pelvis pose and joints, not the estimate) with the
target. The tolerances are those a balancing robot can hold, looser than the kinematic robot's.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from behaviors.nodes.base.common_values import POSE
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.registry.node_registry import by_json_type
from robot.demo.dynamic_session import DynamicSession

pytestmark = pytest.mark.slow


def node(kind: str, name: str, *children: NodeDefinition, **fields: object) -> NodeDefinition:
    definition = by_json_type(kind + "Definition").definition_class(name=name, **fields)
    definition.children.extend(children)
    return definition


def assert_succeeded(session: DynamicSession) -> None:
    assert session.executor is not None
    assert session.succeeded, (session.failures(), session.diagnostics())


def angle_deg(a: pin.SE3, b: pin.SE3) -> float:
    return math.degrees(float(np.linalg.norm(pin.log3(a.rotation.T @ b.rotation))))


def yawed(yaw_deg: float, x: float = 0.0, y: float = 0.0) -> pin.SE3:
    return pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, math.radians(yaw_deg)), np.array([x, y, 0.0]))


def _pose_record(pose: pin.SE3) -> object:
    roll, pitch, yaw = (math.degrees(float(v)) for v in pin.rpy.matrixToRpy(pose.rotation))
    x, y, z = (float(v) for v in pose.translation)
    return POSE.default(x=x, y=y, z=z, yawInDegrees=yaw, pitchInDegrees=pitch, rollInDegrees=roll)


def test_walk_to_a_goal_frame_ends_within_5_cm_and_5_degrees_by_ground_truth() -> None:
    goal = POSE.default(x=1.0, y=0.0, yawInDegrees=30.0)
    session = DynamicSession(
        node(
            "ActionSequence",
            "test",
            node("WalkAction", "walk", goal_pose=goal, parent_frame_name="MidFeetZUp"),
        )
    )
    start = session.true_frame_pose_in_world("MidFeetZUp")
    session.run(20.0)
    assert_succeeded(session)
    expected = start * yawed(30.0, 1.0)
    actual = session.true_frame_pose_in_world("MidFeetZUp")
    distance_m = float(np.linalg.norm(actual.translation[:2] - expected.translation[:2]))
    assert distance_m < 0.05, (actual.translation, expected.translation)
    assert angle_deg(actual, expected) < 5.0
    assert session.sim.ground_truth_message().pelvis_pose.position.z > 0.8  # still standing


def test_arm_palm_pose_in_a_frame_ends_within_2_cm_by_ground_truth() -> None:
    probe = DynamicSession(node("ActionSequence", "idle"), settle_s=0.0)
    chest, palm = (probe.true_frame_pose_in_world(name) for name in ("Chest", "LeftPalm"))
    palm_in_chest = chest.actInv(palm)
    target_in_chest = pin.SE3(
        palm_in_chest.rotation, palm_in_chest.translation + np.array([0.08, -0.05, 0.1])
    )
    session = DynamicSession(
        node(
            "ActionSequence",
            "test",
            node(
                "ArmAction",
                "reach",
                mode="HAND_POSE",
                palm_parent_frame_name="Chest",
                palm_pose=_pose_record(target_in_chest),
                trajectory_duration=1.5,
            ),
        )
    )
    session.run(10.0)
    assert_succeeded(session)
    expected = session.true_frame_pose_in_world("Chest") * target_in_chest
    actual = session.true_frame_pose_in_world("LeftPalm")
    distance_m = float(np.linalg.norm(actual.translation - expected.translation))
    assert distance_m < 0.02, (actual.translation, expected.translation)
    assert angle_deg(actual, expected) < 5.0
