"""bin/perception's LCM edge: captures in, detections out, bad input counted and survived."""

from __future__ import annotations

import math
from collections.abc import Iterator

import lcm
import numpy as np
import pytest

from lcmtypes import (
    camera_image_t,
    channels,
    depth_image_t,
    detection_list_t,
    perception_config_t,
    segmentation_image_t,
)
from robot.estimation.estimator_process import EstimatorProcess
from robot.perception.perception_process import PerceptionProcess
from robot.sim.camera_renderer import CameraRenderer
from robot.sim.sim_process import SimProcess
from robot.sim.simulation import Simulation


class Stack:
    def __init__(self) -> None:
        self.lc = lcm.LCM("memq://")
        self.sim = SimProcess(
            self.lc,
            Simulation("door", seed=2),
            realtime=True,
            camera_rate_hz=50.0,
            renderer_factory=lambda model: CameraRenderer(model),
        )
        self.estimator = EstimatorProcess(self.lc)
        self.perception = PerceptionProcess(self.lc)
        self.detections: list[detection_list_t] = []
        self.colors: list[bytes] = []
        self.depths: list[bytes] = []
        self.segmentations: list[bytes] = []
        self.lc.subscribe(
            channels.DETECTIONS,
            lambda _c, data: self.detections.append(detection_list_t.decode(data)),
        )
        self.lc.subscribe(channels.CAMERA_COLOR, lambda _c, data: self.colors.append(data))
        self.lc.subscribe(channels.CAMERA_DEPTH, lambda _c, data: self.depths.append(data))
        self.lc.subscribe(
            channels.CAMERA_SEGMENTATION, lambda _c, data: self.segmentations.append(data)
        )

    def run(self, ticks: int) -> None:
        self.sim.run_ticks(ticks)
        self.sim.handle_pending()
        self.sim.handle_pending()


@pytest.fixture
def stack() -> Iterator[Stack]:
    try:
        stack = Stack()
    except Exception as error:  # noqa: BLE001 - each GL back end fails its own way
        pytest.skip(f"no offscreen GL (MUJOCO_GL=egl or osmesa needed): {error}")
    yield stack
    stack.perception.close()
    stack.sim.close()


def test_every_capture_gives_detections_from_the_estimated_camera(stack: Stack) -> None:
    stack.run(21)  # captures at ticks 0, 10, 20
    assert stack.perception.published_detections == 3
    assert [d.utime for d in stack.detections] == [0, 20_000, 40_000]
    names = {d.class_name for d in stack.detections[-1].detections}
    assert {"door_panel", "door_lever", "door_frame"} <= names
    assert stack.perception.published_clouds == 1
    assert not stack.perception.rejected


def capture_of(stack: Stack, utime: int) -> dict[str, object]:
    """The last capture's three images, restamped ``utime``."""
    messages = {
        channels.CAMERA_COLOR: camera_image_t.decode(stack.colors[-1]),
        channels.CAMERA_DEPTH: depth_image_t.decode(stack.depths[-1]),
        channels.CAMERA_SEGMENTATION: segmentation_image_t.decode(stack.segmentations[-1]),
    }
    for message in messages.values():
        message.utime = utime
    return messages


def publish(stack: Stack, messages: dict[str, object]) -> None:
    for channel, message in messages.items():
        stack.lc.publish(channel, message.encode())  # type: ignore[attr-defined]


@pytest.mark.parametrize(
    ("spoil", "reason"),
    [
        ("size", "depth image is 160x120 but the color image is 320x240"),
        ("nan", "5 NaN pixels"),
    ],
)
def test_a_bad_capture_is_refused_with_its_reason_and_perception_goes_on(
    stack: Stack, spoil: str, reason: str
) -> None:
    stack.run(1)
    messages = capture_of(stack, 1)
    depth = messages[channels.CAMERA_DEPTH]
    assert isinstance(depth, depth_image_t)
    if spoil == "size":
        depth.width, depth.height = 160, 120
        depth.data = depth.data[: 160 * 120 * 4]
        depth.data_size = len(depth.data)
    else:
        values = np.frombuffer(depth.data, dtype="<f4").copy()
        values[:5] = math.nan
        depth.data = values.tobytes()
    publish(stack, messages)
    stack.run(1)  # the state of the next tick completes the capture
    assert stack.perception.rejected["bad capture"] == 1
    assert reason in stack.perception.heartbeat.last_error
    published = stack.perception.published_detections
    stack.run(20)
    assert stack.perception.published_detections == published + 2


def test_an_unknown_model_name_keeps_the_detector_in_force(stack: Stack) -> None:
    unknown = perception_config_t()
    unknown.model_name = "yolo_nope"
    stack.lc.publish(channels.PERCEPTION_CONFIG, unknown.encode())
    stack.lc.publish(channels.CAMERA_COLOR, b"not a message")
    stack.run(11)
    rejected = stack.perception.rejected
    assert rejected["bad PERCEPTION_CONFIG"] == 1
    assert rejected["undecodable CAMERA_COLOR"] == 1
    assert stack.perception.config.model_name == "sim_segmentation"
    assert stack.perception.published_detections == 2
