"""LCM channel names of the stack, the only place they are spelled out."""

from __future__ import annotations

DEFAULT_LCM_URL = "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304"
"""The robot-internal network: loopback-only multicast, used when LCM_DEFAULT_URL is unset; the
receive buffer fits 1 MB. It must stay ``ttl=0``: nothing on it is authenticated."""
DEFAULT_OPERATOR_LINK_URL = "udpm://239.255.76.68:7668?ttl=0&recv_buf_size=4194304"
"""The operator link, used when HUMANOID_OPERATOR_LINK_URL is unset: loopback-only by default;
``ttl=1`` (on robot and operator alike) lets an operator on another computer of the LAN in."""

# Simulator (the hardware's stand-in) and estimation.
SIM_SENSORS = "SIM_SENSORS"  # sim_sensors_t: joint encoders, IMU, force/torque, every tick
JOINT_COMMAND = "JOINT_COMMAND"  # joint_command_t: controller -> sim, every tick
ROBOT_STATE = "ROBOT_STATE"  # robot_state_estimate_t: estimator -> everyone, every tick
CAMERA_COLOR = "CAMERA_COLOR"  # camera_image_t: head camera color, at camera rate
CAMERA_DEPTH = "CAMERA_DEPTH"  # depth_image_t: head camera depth, same utime as the color image
# segmentation_image_t: the sim's ground-truth class render, same utime as the color image
CAMERA_SEGMENTATION = "CAMERA_SEGMENTATION"
GROUND_TRUTH = "GROUND_TRUTH"  # ground_truth_t: sim truth, for metrics and tests only
SIM_CONTROL = "SIM_CONTROL"  # sim_control_t: reset / pause / resume / push

# Whole-body controller command API, one channel per body part.
CONTROLLER_FOOTSTEPS = "CONTROLLER_FOOTSTEPS"  # footstep_list_t
CONTROLLER_ARM_TRAJECTORY = "CONTROLLER_ARM_TRAJECTORY"  # arm_trajectory_t
CONTROLLER_HAND_POSE_TRAJECTORY = "CONTROLLER_HAND_POSE_TRAJECTORY"  # hand_pose_trajectory_t
CONTROLLER_CHEST_TRAJECTORY = "CONTROLLER_CHEST_TRAJECTORY"  # chest_trajectory_t
CONTROLLER_PELVIS_TRAJECTORY = "CONTROLLER_PELVIS_TRAJECTORY"  # pelvis_trajectory_t
CONTROLLER_NECK_TRAJECTORY = "CONTROLLER_NECK_TRAJECTORY"  # neck_trajectory_t
CONTROLLER_FOOT_TRAJECTORY = "CONTROLLER_FOOT_TRAJECTORY"  # foot_trajectory_t
CONTROLLER_HAND_COMMAND = "CONTROLLER_HAND_COMMAND"  # dexterous_hand_command_t
CONTROLLER_GRIPPER_COMMAND = "CONTROLLER_GRIPPER_COMMAND"  # gripper_command_t
CONTROLLER_WHOLE_BODY_TRAJECTORY = "CONTROLLER_WHOLE_BODY_TRAJECTORY"  # whole_body_trajectory_t
CONTROLLER_MODE = "CONTROLLER_MODE"  # controller_mode_t: WALKING / DAMPING / STOP requests

# Whole-body controller status.
CONTROLLER_STATUS = "CONTROLLER_STATUS"  # controller_status_t: every tick
FOOTSTEP_STATUS = "FOOTSTEP_STATUS"  # footstep_status_t: on lift-off and touchdown
TASK_STATUS = "TASK_STATUS"  # task_status_t: all motion tasks, every tick

# Behavior replication between the robot and the operators (types of the behavior layer).
BEHAVIOR_TREE = "BEHAVIOR_TREE"  # behavior_tree_t: one per replica per tick, 30 Hz
BEHAVIOR_SCENE = "BEHAVIOR_SCENE"  # behavior_scene_t: one per replica per tick, 30 Hz
CLOCK_PING = "CLOCK_PING"  # clock_ping_t: 5 Hz per peer
CLOCK_PONG = "CLOCK_PONG"  # clock_pong_t: one per ping heard

# AI2R: the tree's interface to an external reasoning module.
AI2R_STATUS = "AI2R_STATUS"  # ai2r_status_t: each AI2R node, 10 Hz and after each command
AI2R_COMMAND = "AI2R_COMMAND"  # ai2r_command_t: goto requests from the reasoning module

# Every process.
HEARTBEAT = "HEARTBEAT"  # heartbeat_t: 2 Hz per process

# Perception.
DETECTIONS = "DETECTIONS"  # detection_list_t: one per processed image
POINT_CLOUD = "POINT_CLOUD"  # point_cloud_t: world-frame, voxel-downsampled
PERCEPTION_CONFIG = "PERCEPTION_CONFIG"  # perception_config_t: detector model and classes

# The operator link (a network of its own, see DEFAULT_OPERATOR_LINK_URL).
OPERATOR_LINK_STATUS = "OPERATOR_LINK_STATUS"  # operator_link_status_t: the bridge, 2 Hz
# signed_message_t around a message for the robot's channel of the same name without SIGNED_
SIGNED_BEHAVIOR_TREE = "SIGNED_BEHAVIOR_TREE"
SIGNED_BEHAVIOR_SCENE = "SIGNED_BEHAVIOR_SCENE"
SIGNED_CLOCK_PING = "SIGNED_CLOCK_PING"
SIGNED_AI2R_COMMAND = "SIGNED_AI2R_COMMAND"
SIGNED_CONTROLLER_FOOTSTEPS = "SIGNED_CONTROLLER_FOOTSTEPS"

OPERATOR_OUTBOUND = (
    BEHAVIOR_TREE,
    BEHAVIOR_SCENE,
    CLOCK_PONG,
    AI2R_STATUS,
    HEARTBEAT,
    CONTROLLER_STATUS,
    ROBOT_STATE,
    CAMERA_COLOR,
    DETECTIONS,
    POINT_CLOUD,
)
"""What the bridge forwards from the robot to the operator link (state, camera and point cloud
rate-limited, the cloud also cut to a bounded number of points; detections, a few hundred bytes
per image, at perception's rate for the camera panel's boxes)."""
OPERATOR_INBOUND = (BEHAVIOR_TREE, BEHAVIOR_SCENE, CLOCK_PING, AI2R_COMMAND, CONTROLLER_FOOTSTEPS)
"""What operators may send the robot: signed, on SIGNED_<CHANNEL> of the operator link."""


SIGNED_CHANNELS = {
    BEHAVIOR_TREE: SIGNED_BEHAVIOR_TREE,
    BEHAVIOR_SCENE: SIGNED_BEHAVIOR_SCENE,
    CLOCK_PING: SIGNED_CLOCK_PING,
    AI2R_COMMAND: SIGNED_AI2R_COMMAND,
    CONTROLLER_FOOTSTEPS: SIGNED_CONTROLLER_FOOTSTEPS,
}
"""Each inbound channel -> the operator link channel of its signed messages."""
UNSIGNED_CHANNELS = {signed_channel: inner for inner, signed_channel in SIGNED_CHANNELS.items()}


def signed(channel: str) -> str:
    """The operator link channel that carries signed ``channel`` messages."""
    return SIGNED_CHANNELS[channel]


# Channel -> name of the lcmtypes class published on it; tools and tests check against this.
CHANNEL_TYPES: dict[str, str] = {
    SIM_SENSORS: "sim_sensors_t",
    JOINT_COMMAND: "joint_command_t",
    ROBOT_STATE: "robot_state_estimate_t",
    CAMERA_COLOR: "camera_image_t",
    CAMERA_DEPTH: "depth_image_t",
    CAMERA_SEGMENTATION: "segmentation_image_t",
    GROUND_TRUTH: "ground_truth_t",
    SIM_CONTROL: "sim_control_t",
    CONTROLLER_FOOTSTEPS: "footstep_list_t",
    CONTROLLER_ARM_TRAJECTORY: "arm_trajectory_t",
    CONTROLLER_HAND_POSE_TRAJECTORY: "hand_pose_trajectory_t",
    CONTROLLER_CHEST_TRAJECTORY: "chest_trajectory_t",
    CONTROLLER_PELVIS_TRAJECTORY: "pelvis_trajectory_t",
    CONTROLLER_NECK_TRAJECTORY: "neck_trajectory_t",
    CONTROLLER_FOOT_TRAJECTORY: "foot_trajectory_t",
    CONTROLLER_HAND_COMMAND: "dexterous_hand_command_t",
    CONTROLLER_GRIPPER_COMMAND: "gripper_command_t",
    CONTROLLER_WHOLE_BODY_TRAJECTORY: "whole_body_trajectory_t",
    CONTROLLER_MODE: "controller_mode_t",
    CONTROLLER_STATUS: "controller_status_t",
    FOOTSTEP_STATUS: "footstep_status_t",
    TASK_STATUS: "task_status_t",
    BEHAVIOR_TREE: "behavior_tree_t",
    BEHAVIOR_SCENE: "behavior_scene_t",
    CLOCK_PING: "clock_ping_t",
    CLOCK_PONG: "clock_pong_t",
    AI2R_STATUS: "ai2r_status_t",
    AI2R_COMMAND: "ai2r_command_t",
    HEARTBEAT: "heartbeat_t",
    DETECTIONS: "detection_list_t",
    POINT_CLOUD: "point_cloud_t",
    PERCEPTION_CONFIG: "perception_config_t",
    OPERATOR_LINK_STATUS: "operator_link_status_t",
    **{signed_channel: "signed_message_t" for signed_channel in SIGNED_CHANNELS.values()},
}
