"""LCM event log -> MCAP for Foxglove: every channel as JSON with its JSON Schema, plus
Foxglove's own schemas for what its panels draw."""

from __future__ import annotations

import base64
import importlib
import json
import struct
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import foxglove
from foxglove.channels import (
    FrameTransformsChannel,
    PointCloudChannel,
    RawImageChannel,
    SceneUpdateChannel,
)

from lcmtypes import channels as lcm_channels
from lcmtypes import lcm_json
from robot.logs import foxglove_conversions as convert
from robot.logs.log_replayer import open_log
from robot.model.robot_description import load_robot_description
from robot.model.robot_frames import RobotFrames

US_TO_NS = 1000
UNKNOWN_SCHEMA = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": "undecodable LCM message",
    "type": "object",
    "properties": {
        "size": {"type": "integer", "description": "bytes"},
        "data": {"type": "string", "contentEncoding": "base64"},
    },
}
TRANSFORMS_TOPIC = "/tf"
CAMERA_TOPIC = "/camera/color"
POINT_CLOUD_TOPIC = "/point_cloud"
ROBOT_TOPIC = "/robot/geometry"
SCENE_TOPIC = "/behavior/scene"
FOOTSTEPS_TOPIC = "/controller/footsteps"


@dataclass
class ExportSummary:
    """What an export wrote.

    Attributes:
        lcm_counts: LCM channel -> events read (each became one JSON message on that topic).
        types: LCM channel -> the LCM type its messages were read as ("" if none fits).
        foxglove_counts: Foxglove topic -> messages written with a Foxglove schema.
        undecodable: LCM channel -> events that did not decode as the channel's type.
    """

    lcm_counts: Counter[str] = field(default_factory=Counter)
    types: dict[str, str] = field(default_factory=dict)
    foxglove_counts: Counter[str] = field(default_factory=Counter)
    undecodable: Counter[str] = field(default_factory=Counter)


class McapExporter:
    """Writes one MCAP file from one LCM log.

    Each LCM channel becomes a topic of the same name with ``json`` messages and a
    ``jsonschema`` schema named after its type (``lcmtypes.robot_state_estimate_t``). A
    channel's type is the one ``lcmtypes.channels.CHANNEL_TYPES`` names, else the one whose
    fingerprint the first message carries; a message that does not decode is written as its
    size and base64 bytes. Foxglove-schema topics are added beside: ``/tf``, ``/camera/color``,
    ``/point_cloud``, ``/robot/geometry``, ``/behavior/scene`` (the robot's scene) and
    ``/controller/footsteps``. Log times are the LCM event times, in nanoseconds.

    Args:
        log_path: the LCM event log.
        out_path: the MCAP file to write.
        overwrite: replace ``out_path`` if it exists.
    """

    def __init__(self, log_path: Path, out_path: Path, overwrite: bool = False) -> None:
        self.log = open_log(log_path)
        self.out_path = out_path
        self.overwrite = overwrite
        self.summary = ExportSummary()
        self._context = foxglove.Context()
        self._json_channels: dict[str, foxglove.Channel] = {}
        self._classes: dict[str, type | None] = {}
        self._transforms = convert.RobotTransforms(RobotFrames(load_robot_description()))
        self._typed: dict[str, Any] = {}
        self._robot_drawn = False

    def run(self) -> ExportSummary:
        """Convert the whole log."""
        writer = foxglove.open_mcap(
            str(self.out_path), allow_overwrite=self.overwrite, context=self._context
        )
        try:
            while (event := self.log.read_next_event()) is not None:
                self._export(event)
        finally:
            writer.close()
        return self.summary

    def _export(self, event: Any) -> None:
        channel, log_time = event.channel, event.timestamp * US_TO_NS
        self.summary.lcm_counts[channel] += 1
        cls = self._class_for(channel, event.data)
        message = None
        if cls is not None:
            try:
                message = cls.decode(event.data)  # type: ignore[attr-defined]
            except (ValueError, IndexError, struct.error):
                self.summary.undecodable[channel] += 1
        if message is None:
            payload = {"size": len(event.data), "data": base64.b64encode(event.data).decode()}
        else:
            payload = lcm_json.to_json(message)
        self._json_channel(channel, cls).log(json.dumps(payload).encode(), log_time=log_time)
        if message is not None:
            self._export_foxglove(channel, message, log_time)

    def _class_for(self, channel: str, data: bytes) -> type | None:
        if channel not in self._classes:
            cls = None
            type_name = lcm_channels.CHANNEL_TYPES.get(channel)
            if type_name is not None:
                cls = getattr(importlib.import_module(f"lcmtypes.{type_name}"), type_name)
            else:
                cls = lcm_json.types_by_fingerprint().get(bytes(data[:8]))
            self._classes[channel] = cls
            self.summary.types[channel] = cls.__name__ if cls is not None else ""
        return self._classes[channel]

    def _json_channel(self, channel: str, cls: type | None) -> foxglove.Channel:
        if channel not in self._json_channels:
            if cls is None:
                name, schema = "lcm_undecodable", UNKNOWN_SCHEMA
            else:
                name, schema = f"lcmtypes.{cls.__name__}", lcm_json.json_schema(cls.__name__)
            self._json_channels[channel] = foxglove.Channel(
                channel,
                schema=foxglove.Schema(
                    name=name, encoding="jsonschema", data=json.dumps(schema).encode()
                ),
                message_encoding="json",
                context=self._context,
            )
        return self._json_channels[channel]

    def _typed_channel(self, topic: str, kind: Callable[..., Any]) -> Any:
        if topic not in self._typed:
            self._typed[topic] = kind(topic, context=self._context)
        return self._typed[topic]

    def _log(self, topic: str, kind: Callable[..., Any], message: Any, log_time: int) -> None:
        self._typed_channel(topic, kind).log(message, log_time=log_time)
        self.summary.foxglove_counts[topic] += 1

    def _export_foxglove(self, channel: str, message: Any, log_time: int) -> None:
        if channel == lcm_channels.ROBOT_STATE:
            if not self._robot_drawn:
                geometry = convert.robot_geometry(
                    str(self._transforms.frames.description.model_path), message.utime
                )
                self._log(ROBOT_TOPIC, SceneUpdateChannel, geometry, log_time)
                self._robot_drawn = True
            self._log(TRANSFORMS_TOPIC, FrameTransformsChannel,
                      self._transforms.transforms(message), log_time)
        elif channel == lcm_channels.CAMERA_COLOR:
            image = convert.raw_image(message)
            if image is not None:
                self._log(CAMERA_TOPIC, RawImageChannel, image, log_time)
                self._log(TRANSFORMS_TOPIC, FrameTransformsChannel,
                          convert.camera_optical_transform(message), log_time)
        elif channel == lcm_channels.POINT_CLOUD:
            self._log(POINT_CLOUD_TOPIC, PointCloudChannel, convert.point_cloud(message), log_time)
        elif channel == lcm_channels.BEHAVIOR_SCENE and message.sender_role == 0:
            self._log(SCENE_TOPIC, SceneUpdateChannel, convert.scene_objects(message), log_time)
        elif channel == lcm_channels.CONTROLLER_FOOTSTEPS:
            self._log(FOOTSTEPS_TOPIC, SceneUpdateChannel, convert.footsteps(message), log_time)

