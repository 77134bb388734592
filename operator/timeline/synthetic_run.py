"""A synthetic recorded run for the timeline's benchmark and tests: a robot replica executing a
library tree leaf by leaf (some leaves fail), an operator editing it, and beside it what the
twin, camera and plots panels show (robot state, controller status, camera images with
detections, heartbeats), written as a standard LCM event log."""

from __future__ import annotations

import random
from pathlib import Path

import lcm

from behaviors.fields.replica_role import ReplicaRole
from behaviors.io import BehaviorFileLoader
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition
from behaviors.sync import scene_message_codec
from behaviors.sync import tree_message_codec as codec
from behaviors.sync.scene_replica import SceneReplica
from behaviors.sync.tree_replica import TreeReplica
from lcmtypes import (
    camera_image_t,
    channels,
    controller_status_t,
    detection_list_t,
    detection_t,
    heartbeat_t,
    robot_state_estimate_t,
)

RATE_HZ = 30
START_US = 1_800_000_000_000_000
LEAF_TICKS = 45
"""Each leaf executes for 1.5 s."""
HEARTBEAT_TICKS = 15
"""Each process beats twice a second, as ``HeartbeatPublisher`` does."""
PROCESSES = (("behavior", 30.0), ("controller", 500.0))
SCENE_OBJECT = "DoorPanel"
SCENE_FROM_S = 2.0
"""The robot's scene holds SCENE_OBJECT from then on, at x = 1 + 0.1 per second of the run."""


def write_synthetic_run(
    path: Path,
    duration_s: float,
    tree: str = "door/DoorTraversal.json",
    edit_every_s: float = 7.0,
    seed: int = 0,
) -> None:
    """Write the run: per tick (30 Hz) one robot BEHAVIOR_TREE publication, one ROBOT_STATE and
    one CONTROLLER_STATUS (its QP time is ``1 + tick % 10`` hundred microseconds); operator
    publications for three ticks after each edit and once a second; one 32x24 CAMERA_COLOR per
    second (every byte ``tick % 256``) with a DETECTIONS of one door panel box at x = the
    second; a HEARTBEAT of the behavior and the controller twice a second; per tick the robot's
    BEHAVIOR_SCENE, empty before ``SCENE_FROM_S`` and then holding ``SCENE_OBJECT``. The
    operator edits every ``edit_every_s``: a field, a move, an insert or a delete, in turn."""
    rng = random.Random(seed)
    robot = TreeReplica(ReplicaRole.ROBOT, 0x5EED, now_s=0.0)
    robot.replace_root(BehaviorFileLoader().load(tree).root)
    operator = TreeReplica(ReplicaRole.OPERATOR, 0x0BE, now_s=0.0)
    scene = SceneReplica(robot)
    log = lcm.EventLog(str(path), "w", overwrite=True)
    state = robot_state_estimate_t()
    state.pelvis_pose.orientation.w = 1.0
    image = camera_image_t()
    image.camera_name, image.width, image.height, image.encoding = "head", 32, 24, "rgb8"
    image.data_size = 32 * 24 * 3
    status = controller_status_t()
    detections = detection_list_t()
    detections.image_width, detections.image_height = image.width, image.height
    door = detection_t()
    door.class_name, door.confidence, door.y_min, door.y_max = "door_panel", 0.9, 2.0, 20.0
    detections.detections, detections.num_detections = [door], 1
    edits = 0
    running: ActionNodeState | None = None
    for tick in range(round(duration_s * RATE_HZ)):
        now_s = tick / RATE_HZ
        utime = START_US + round(now_s * 1e6)
        robot.now_s = operator.now_s = now_s
        robot.apply_received(now_s)
        running = _execute(robot, tick, running, rng)
        robot_data = codec.encode(robot.publish(utime))
        log.write_event(utime, channels.BEHAVIOR_TREE, robot_data)
        operator.receive(codec.decode(robot_data))
        operator.apply_received(now_s)
        since_edit = tick % round(edit_every_s * RATE_HZ)
        if tick and since_edit == 0 and operator.tree is not None:
            _edit(operator, edits, rng)
            edits += 1
        if since_edit < 3 or tick % RATE_HZ == 0:  # idle, the operator's messages are not needed
            operator_data = codec.encode(operator.publish(utime))
            log.write_event(utime + 100, channels.BEHAVIOR_TREE, operator_data)
            robot.receive(codec.decode(operator_data))
        if now_s >= SCENE_FROM_S:
            x = 1.0 + 0.1 * now_s
            pose = {"x": x, "y": 0.0, "z": 1.0, "yawInDegrees": 0.0, "pitchInDegrees": 0.0,
                    "rollInDegrees": 0.0}
            scene.put(SCENE_OBJECT, pose=pose, is_established=True)
        scene_data = scene_message_codec.encode(scene.publish(utime))
        log.write_event(utime + 50, channels.BEHAVIOR_SCENE, scene_data)
        state.utime = utime
        state.pelvis_pose.position.x = 0.01 * now_s
        log.write_event(utime + 200, channels.ROBOT_STATE, state.encode())
        status.utime, status.qp_solve_time_s = utime, 1e-4 * (1 + tick % 10)
        log.write_event(utime + 250, channels.CONTROLLER_STATUS, status.encode())
        if tick % RATE_HZ == 0:
            image.utime = detections.utime = utime
            image.data = bytes([tick % 256]) * image.data_size
            log.write_event(utime + 300, channels.CAMERA_COLOR, image.encode())
            door.x_min, door.x_max = float(tick // RATE_HZ % 20), float(tick // RATE_HZ % 20 + 8)
            log.write_event(utime + 350, channels.DETECTIONS, detections.encode())
        if tick % HEARTBEAT_TICKS == 0:
            for number, (name, rate_hz) in enumerate(PROCESSES):
                log.write_event(utime + 400 + number, channels.HEARTBEAT,
                                _heartbeat(name, rate_hz, utime).encode())
    log.close()


def _heartbeat(name: str, rate_hz: float, utime: int) -> heartbeat_t:
    beat = heartbeat_t()
    beat.utime, beat.process_name, beat.hostname, beat.pid = utime, name, "synthetic", 1
    beat.rate_hz = beat.expected_rate_hz = rate_hz
    return beat


def _execute(
    robot: TreeReplica, tick: int, running: ActionNodeState | None, rng: random.Random
) -> ActionNodeState | None:
    if tick % LEAF_TICKS:
        if running is not None:
            running.elapsed_execution_time = (tick % LEAF_TICKS) / RATE_HZ
        return running
    if running is not None and running.id in robot.tree:  # type: ignore[operator]
        running.is_executing = False
        running.has_failed = rng.random() < 0.1
    leaves = [leaf for leaf in robot.tree.leaves() if isinstance(leaf, ActionNodeState)]  # type: ignore[union-attr]
    if not leaves:
        return None
    leaf = leaves[(tick // LEAF_TICKS) % len(leaves)]
    leaf.is_executing = True
    leaf.has_failed = False
    return leaf


def _edit(operator: TreeReplica, number: int, rng: random.Random) -> None:
    tree = operator.tree
    assert tree is not None
    nodes = [state for state in tree if state is not tree.root]
    groups = [state for state in tree if not state.definition.is_leaf]
    kind = number % 4
    if kind == 0 or len(nodes) < 10:
        node = rng.choice(nodes)
        operator.set_field(node.id, "notes", f"edit {number}")
    elif kind == 1:
        node = rng.choice([n for n in nodes if n.parent is not None and len(n.parent.children) > 1]
                          or nodes)
        assert node.parent is not None
        operator.move(node.id, node.parent.id, 0)
    elif kind == 2:
        parent = rng.choice(groups)
        operator.insert(WaitActionDefinition(name=f"inserted {number}"), parent.id, 0)
    else:
        leaf = rng.choice([n for n in nodes if not n.children])
        operator.remove(leaf.id)
