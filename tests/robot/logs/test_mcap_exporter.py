"""Tests of the MCAP export on a small log of real messages: channels, schemas, counts."""

from __future__ import annotations

import json
from pathlib import Path

import lcm
import pytest
from mcap.reader import make_reader

from lcmtypes import (
    behavior_scene_t,
    camera_image_t,
    channels,
    footstep_list_t,
    footstep_t,
    point_cloud_t,
    robot_state_estimate_t,
    scene_object_t,
)
from robot.logs.mcap_exporter import McapExporter
from robot.model.robot_description import load_robot_description

START_US = 1_700_000_000_000_000


def robot_state(utime: int) -> robot_state_estimate_t:
    description = load_robot_description()
    message = robot_state_estimate_t()
    message.utime = utime
    message.pelvis_pose.position.z = description.standing_pelvis_height_m
    message.pelvis_pose.position.x = 0.5
    message.pelvis_pose.orientation.w = 1.0
    message.joint_names = list(description.joint_names)
    message.num_joints = len(message.joint_names)
    message.position = [float(v) for v in description.standing_posture]
    message.velocity = [0.0] * message.num_joints
    return message


def small_log(path: Path) -> dict[str, int]:
    image = camera_image_t()
    image.camera_name, image.width, image.height, image.encoding = "head", 4, 2, "rgb8"
    image.camera_pose.orientation.w = 1.0
    image.data = bytes(range(24))
    image.data_size = 24
    cloud = point_cloud_t()
    cloud.frame_name, cloud.num_points = "world", 3
    cloud.x, cloud.y, cloud.z = [0.0, 1.0, 2.0], [0.0] * 3, [1.0] * 3
    cloud.colors_size, cloud.colors_rgb = 9, bytes(range(9))
    scene = behavior_scene_t()
    item = scene_object_t()
    item.name, item.object_type, item.parent_frame_name = "door", "DOOR_FRAME", "World"
    scene.objects, scene.number_of_objects = [item], 1
    steps = footstep_list_t()
    steps.footsteps = [footstep_t(), footstep_t()]
    steps.footsteps[1].side = footstep_t.RIGHT
    for step in steps.footsteps:
        step.sole_pose.orientation.w = 1.0
    steps.num_footsteps = 2
    events = [(channels.ROBOT_STATE, robot_state(i).encode()) for i in range(5)]
    events += [(channels.CAMERA_COLOR, image.encode())] * 2
    events += [(channels.POINT_CLOUD, cloud.encode()), (channels.BEHAVIOR_SCENE, scene.encode())]
    events += [(channels.CONTROLLER_FOOTSTEPS, steps.encode()), ("SOMETHING_ELSE", b"\x01\x02")]
    events += [(channels.ROBOT_STATE, b"truncated")]
    log = lcm.EventLog(str(path), "w")
    counts: dict[str, int] = {}
    for index, (channel, data) in enumerate(events):
        log.write_event(START_US + 1000 * index, channel, data)
        counts[channel] = counts.get(channel, 0) + 1
    log.close()
    return counts


@pytest.fixture(scope="module")
def exported(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, int], object]:
    folder = tmp_path_factory.mktemp("mcap")
    counts = small_log(folder / "run.lcmlog")
    summary = McapExporter(folder / "run.lcmlog", folder / "run.mcap").run()
    return folder / "run.mcap", counts, summary


def read(path: Path) -> tuple[dict[str, tuple[str, str, str]], dict[str, int], list]:
    with path.open("rb") as stream:
        reader = make_reader(stream)
        summary = reader.get_summary()
        assert summary is not None and summary.statistics is not None
        topics = {
            channel.topic: (
                channel.message_encoding,
                summary.schemas[channel.schema_id].name,
                summary.schemas[channel.schema_id].encoding,
            )
            for channel in summary.channels.values()
        }
        counts = {
            summary.channels[channel_id].topic: count
            for channel_id, count in summary.statistics.channel_message_counts.items()
        }
        messages = list(reader.iter_messages())
    return topics, counts, messages


def test_every_lcm_channel_is_a_json_topic_with_its_schema_and_count(exported) -> None:
    path, lcm_counts, _ = exported
    topics, counts, _ = read(path)
    for channel, count in lcm_counts.items():
        assert counts[channel] == count
        assert topics[channel][0] == "json" and topics[channel][2] == "jsonschema"
    assert topics[channels.ROBOT_STATE][1] == "lcmtypes.robot_state_estimate_t"
    assert topics["SOMETHING_ELSE"][1] == "lcm_undecodable"


def test_foxglove_schemas_draw_transforms_image_cloud_and_scene(exported) -> None:
    path, _, summary = exported
    topics, counts, _ = read(path)
    assert topics["/tf"][1] == "foxglove.FrameTransforms"
    assert topics["/camera/color"][1] == "foxglove.RawImage"
    assert topics["/point_cloud"][1] == "foxglove.PointCloud"
    for topic in ("/robot/geometry", "/behavior/scene", "/controller/footsteps"):
        assert topics[topic][1] == "foxglove.SceneUpdate"
    assert counts["/camera/color"] == 2 and counts["/point_cloud"] == 1
    assert counts["/tf"] == 5 + 2  # each state, and the optical frame of each image
    assert summary.undecodable[channels.ROBOT_STATE] == 1


def test_json_messages_carry_the_decoded_fields_at_the_lcm_times(exported) -> None:
    path, _, _ = exported
    _, _, messages = read(path)
    states = [
        (message.log_time, json.loads(message.data))
        for _, channel, message in messages
        if channel.topic == channels.ROBOT_STATE
    ]
    assert states[0][0] == START_US * 1000
    assert states[0][1]["pelvis_pose"]["position"]["x"] == 0.5
    assert states[-1][1]["size"] == len(b"truncated")  # the bad one, as bytes
