"""The 3D twin panel: the robot at its estimated state and the scene's objects; orbit/pan/zoom."""

from __future__ import annotations

from typing import Any

import dearpygui.dearpygui as dpg
import numpy as np
from operator_ui.app import window_tags
from operator_ui.panels.panel import Panel
from operator_ui.twin.twin_pose import Marker, OrbitCamera, RobotPose
from operator_ui.twin.twin_renderer import TwinRenderer

from lcmtypes import channels

OBJECT_RGBA = (1.0, 0.8, 0.1, 1.0)
WORLD = "World"


def robot_pose(message: Any) -> RobotPose:
    """The pose of a ``robot_state_estimate_t``."""
    position = message.pelvis_pose.position
    orientation = message.pelvis_pose.orientation
    return RobotPose(
        (position.x, position.y, position.z),
        (orientation.w, orientation.x, orientation.y, orientation.z),
        dict(zip(message.joint_names, message.position)),
    )


class TwinPanel(Panel):
    """Feeds the render thread the latest ``ROBOT_STATE`` and scene objects; shows its image.

    The image is a raw float texture updated in place only when the thread has a new frame.
    Drag with the left button to orbit, the right to pan; the wheel zooms. Scene objects whose
    pose is in the world frame are drawn as spheres. Planned footsteps, hand goals and the
    point cloud are not drawn yet.
    """

    tag = window_tags.TWIN
    title = "3D twin"

    def __init__(self, ui: Any, renderer: TwinRenderer) -> None:
        super().__init__(ui)
        self.renderer = renderer
        self.camera = OrbitCamera()

    def build_content(self) -> None:
        width, height = self.renderer.width_px, self.renderer.height_px
        self._buffer = np.zeros(width * height * 3, dtype=np.float32)
        self._version = 0
        self._utime = -1
        self._pose: RobotPose | None = None
        self._source: Any = None
        registry = dpg.add_texture_registry()
        dpg.add_raw_texture(
            width,
            height,
            self._buffer,
            format=dpg.mvFormat_Float_rgb,
            tag="twin-texture",
            parent=registry,
        )
        dpg.add_text("waiting for ROBOT_STATE", tag="twin-status")
        dpg.add_image("twin-texture", tag="twin-image")
        with dpg.handler_registry():
            dpg.add_mouse_wheel_handler(callback=self._wheel)
            dpg.add_mouse_drag_handler(button=dpg.mvMouseButton_Left, callback=self._orbit)
            dpg.add_mouse_drag_handler(button=dpg.mvMouseButton_Right, callback=self._pan)
        self._last_drag = (0.0, 0.0)

    def draw(self) -> None:
        messages = self.ui.messages()
        message = messages.latest(channels.ROBOT_STATE)
        if message is None and messages is not self._source:  # a log's time before any state
            self._pose = None
        self._source = messages
        if message is not None and message.utime != self._utime:
            self._utime = message.utime
            self._pose = robot_pose(message)
        markers = tuple(
            Marker((item.pose["x"], item.pose["y"], item.pose["z"]), OBJECT_RGBA, name)
            for name, item in sorted(self.ui.client.scene.objects.items())
            if item.parent_frame_name == WORLD
        )
        self.renderer.show(self._pose, self.camera, markers)
        latest = self.renderer.frame(self._version)
        if latest is not None:
            image, self._version = latest
            self._buffer[:] = image.ravel() / 255.0
        if self.renderer.error:
            status = self.renderer.error
        elif self._pose is None:
            status = f"waiting for {channels.ROBOT_STATE} (drawing the model at its origin)"
        else:
            status = (
                f"robot at ({self._pose.pelvis_position[0]:.2f}, "
                f"{self._pose.pelvis_position[1]:.2f}) m; {self.renderer.frames_rendered} frames, "
                f"last {1e3 * self.renderer.render_time_s:.0f} ms; drag to orbit/pan, wheel zooms"
            )
        dpg.set_value("twin-status", status)

    def _hovered(self) -> bool:
        return bool(dpg.is_item_hovered("twin-image"))

    def _wheel(self, sender: Any, steps: float) -> None:
        if self._hovered():
            self.camera = self.camera.zoom(steps)

    def _drag(self, delta: Any) -> tuple[float, float]:
        _button, dx, dy = delta
        last = self._last_drag
        self._last_drag = (dx, dy)
        if abs(dx) < abs(last[0]) or abs(dy) < abs(last[1]):
            last = (0.0, 0.0)  # a new drag started
        return dx - last[0], dy - last[1]

    def _orbit(self, sender: Any, delta: Any) -> None:
        if self._hovered():
            self.camera = self.camera.orbit(*self._drag(delta))

    def _pan(self, sender: Any, delta: Any) -> None:
        if self._hovered():
            self.camera = self.camera.pan(*self._drag(delta))

    def state(self) -> dict[str, Any]:
        return {
            "status": dpg.get_value("twin-status"),
            "frames_rendered": self.renderer.frames_rendered,
            "render_time_ms": 1e3 * self.renderer.render_time_s,
            "error": self.renderer.error,
            "camera": self.camera._asdict(),
            "mean_intensity": float(self._buffer.mean()),
        }
