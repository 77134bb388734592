"""The camera panel: the head camera's color image, with the latest detections drawn over it."""

from __future__ import annotations

from typing import Any

import dearpygui.dearpygui as dpg
import numpy as np
from operator_ui.app import window_tags
from operator_ui.panels.panel import Panel

from lcmtypes import channels

SHOWN_WIDTH = 640
BOX_COLOR = (255, 220, 40, 255)
ENCODINGS = {"rgb8": (3, False), "bgr8": (3, True), "mono8": (1, False)}


def image_rgb(message: Any) -> np.ndarray:
    """A camera_image_t as float RGB in [0, 1], rows top first; raises ValueError."""
    layout = ENCODINGS.get(message.encoding)
    if layout is None:
        raise ValueError(
            f"camera encoding '{message.encoding}' is not shown; known: {', '.join(ENCODINGS)}"
        )
    channels_per_pixel, reversed_order = layout
    pixels = np.frombuffer(bytes(message.data), dtype=np.uint8)
    expected = message.width * message.height * channels_per_pixel
    if pixels.size != expected:
        raise ValueError(f"camera image has {pixels.size} bytes, expected {expected}")
    image = pixels.reshape(message.height, message.width, channels_per_pixel)
    if channels_per_pixel == 1:
        image = np.repeat(image, 3, axis=2)
    if reversed_order:
        image = image[:, :, ::-1]
    return image.astype(np.float32) / 255.0


class CameraPanel(Panel):
    """A raw float texture updated in place when a new image arrives (not every frame)."""

    tag = window_tags.CAMERA
    title = "Camera"
    draws_while_hidden = False

    def build_content(self) -> None:
        self._size: tuple[int, int] | None = None
        self._buffer: np.ndarray | None = None
        self._image_utime = -1
        self._detections_utime = -1
        self._boxes: list[dict[str, Any]] = []
        self._source: Any = None
        self._registry = dpg.add_texture_registry()
        dpg.add_text(f"waiting for {channels.CAMERA_COLOR}", tag="camera-status")
        dpg.add_drawlist(1, 1, tag="camera-drawlist", show=False)

    def _make_texture(self, width: int, height: int) -> None:
        if dpg.does_item_exist("camera-texture"):
            dpg.delete_item("camera-drawlist", children_only=True)
            dpg.delete_item("camera-texture")
        self._buffer = np.zeros(width * height * 3, dtype=np.float32)
        dpg.add_raw_texture(
            width,
            height,
            self._buffer,
            format=dpg.mvFormat_Float_rgb,
            tag="camera-texture",
            parent=self._registry,
        )
        shown_height = round(SHOWN_WIDTH * height / width)
        dpg.configure_item("camera-drawlist", width=SHOWN_WIDTH, height=shown_height, show=True)
        dpg.draw_image(
            "camera-texture", (0, 0), (SHOWN_WIDTH, shown_height), parent="camera-drawlist"
        )
        dpg.add_draw_layer(tag="camera-boxes", parent="camera-drawlist")
        self._size = (width, height)

    def draw(self) -> None:
        messages = self.ui.messages()
        image = messages.latest(channels.CAMERA_COLOR)
        if messages is not self._source:  # the timeline moved, or closed: back to live
            self._source = messages
            if image is None and self._buffer is not None:
                self._buffer[:] = 0.0
                self._image_utime = -1
                dpg.set_value("camera-status", f"waiting for {channels.CAMERA_COLOR}")
            if messages.latest(channels.DETECTIONS) is None and self._size is not None:
                dpg.delete_item("camera-boxes", children_only=True)
                self._detections_utime, self._boxes = -1, []
        if image is not None and image.utime != self._image_utime:
            self._image_utime = image.utime
            try:
                rgb = image_rgb(image)
            except ValueError as error:
                dpg.set_value("camera-status", str(error))
                return
            if self._size != (image.width, image.height):
                self._make_texture(image.width, image.height)
            assert self._buffer is not None
            self._buffer[:] = rgb.ravel()
            age = messages.age_s(channels.CAMERA_COLOR) or 0.0
            dpg.set_value(
                "camera-status",
                f"{image.camera_name} {image.width}x{image.height}, {age:.1f} s old",
            )
        detections = messages.latest(channels.DETECTIONS)
        if (
            detections is not None
            and self._size is not None
            and detections.utime != self._detections_utime
        ):
            self._detections_utime = detections.utime
            self._draw_boxes(detections)

    def _draw_boxes(self, detections: Any) -> None:
        dpg.delete_item("camera-boxes", children_only=True)
        assert self._size is not None
        scale = SHOWN_WIDTH / max(1, detections.image_width or self._size[0])
        self._boxes = []
        for detection in detections.detections:
            box = (detection.x_min, detection.y_min, detection.x_max, detection.y_max)
            dpg.draw_rectangle(
                (box[0] * scale, box[1] * scale),
                (box[2] * scale, box[3] * scale),
                color=BOX_COLOR,
                parent="camera-boxes",
            )
            dpg.draw_text(
                (box[0] * scale, max(0.0, box[1] * scale - 14)),
                f"{detection.class_name} {detection.confidence:.2f}",
                color=BOX_COLOR,
                size=13,
                parent="camera-boxes",
            )
            self._boxes.append({"class": detection.class_name, "box": list(box)})

    def state(self) -> dict[str, Any]:
        return {
            "status": dpg.get_value("camera-status"),
            "image_size": list(self._size) if self._size else None,
            "mean_intensity": float(self._buffer.mean()) if self._buffer is not None else None,
            "detections": self._boxes,
        }
