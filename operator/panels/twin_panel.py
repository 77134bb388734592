"""The 3D twin panel: the robot, scene objects, leaves' goals, the selection's frames, cloud."""

from __future__ import annotations

from typing import Any

import dearpygui.dearpygui as dpg
import numpy as np
from operator_ui.app import window_tags
from operator_ui.panels.panel import Panel
from operator_ui.twin.frame_references import ResolvedFrame, reference_markers, references_line
from operator_ui.twin.leaf_overlays import leaf_overlays, node_frames
from operator_ui.twin.live_frames import LiveFrames
from operator_ui.twin.twin_pose import Marker, OrbitCamera, RobotPose, TwinCloud, standing_pose
from operator_ui.twin.twin_renderer import TwinRenderer

from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.base.node_state import NodeState
from behaviors.tree.behavior_tree import BehaviorTree
from lcmtypes import channels
from robot.model.robot_description import load_robot_description

OBJECT_RGBA = (1.0, 0.8, 0.1, 1.0)
CLOUD_RGB = (0.45, 0.75, 1.0)
"""Points of a cloud without colour."""
MAX_DRAWN_POINTS = 300
"""The most points of a cloud the twin draws (every k-th): each is a geom of its own, and on
CPU-only Mesa each cost about 0.4-0.6 ms of render time (400 points took a 180 ms frame to 430)."""
WORLD_FRAMES = ("world", "World")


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
    """Feeds the render thread the robot, the scene, the leaves' overlays and the cloud.

    Before the first ``ROBOT_STATE`` the robot is drawn in its nominal stance at the origin.
    The image is a raw float texture updated in place only when the thread has a new frame.
    Drag with the left button to orbit, the right to pan; the wheel zooms. Poses resolve in
    the live frames (``LiveFrames``: robot frames from ``ROBOT_STATE``, scene objects from the
    scene replica), as the robot's executor resolves them: scene objects are drawn as yellow
    spheres; the selected leaf and every executing leaf draw their footsteps (an executing
    walk the steps the robot sent, done ones grey; any other walk a preview planned from the
    stance now), their hand, foot, pelvis or chest goal, or their screw axis and palm path
    (``leaf_overlays``); the frames the selected node's parameters name (of any node type:
    a hand goal's frame, a door object's frames) are drawn as axes, and one that does not
    resolve is said under the image; the latest ``POINT_CLOUD`` is drawn as small cubes, at
    most ``MAX_DRAWN_POINTS``. What cannot be drawn (a frame that does not resolve, a cloud in
    another frame than World) is said under the image. While the timeline shows a log, the
    robot, cloud, scene objects and leaves' overlays are the log's at its time (its tree's
    executing leaves, and the selected node if the log's tree has it).
    """

    tag = window_tags.TWIN
    title = "3D twin"

    def __init__(self, ui: Any, renderer: TwinRenderer) -> None:
        super().__init__(ui)
        self.renderer = renderer
        self.camera = OrbitCamera()
        description = load_robot_description()
        self.default_pose = standing_pose(description)
        self.live = LiveFrames(description)
        self._cloud: TwinCloud | None = None
        self._cloud_message: Any = None
        self._cloud_problem = ""
        self._notes: list[str] = []
        self._problems: list[str] = []
        self._markers: tuple[Marker, ...] = ()
        self._selected_frames: list[ResolvedFrame] = []
        self._frames_line = ""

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
        dpg.add_text("", tag="twin-overlays", wrap=width)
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
        # a log shown on the timeline: its tree's leaves and its scene, not the live ones
        replay = self.ui.replay
        scene_objects = self.ui.client.scene.objects if replay is None else replay.scene_objects
        self.live.update(message, scene_objects)
        frames = self.live.frames
        markers = [
            Marker(
                tuple(float(v) for v in frames.pose_in_world(name).translation), OBJECT_RGBA, name
            )
            for name in sorted(scene_objects)
            if frames.has(name)
        ]
        tree = self.ui.client.replica.tree if replay is None else replay.replica.tree
        selected = self.ui.selected()
        if replay is not None:  # the same node in the log's tree, if it has it
            in_log = tree is not None and selected is not None and selected.id in tree
            selected = tree.node(selected.id) if in_log else None  # type: ignore[union-attr]
        overlays = leaf_overlays(self._leaves(tree, selected), frames)
        for overlay in overlays:
            markers.extend(overlay.markers)
        self._selected_frames = [] if selected is None else node_frames(selected, frames)
        markers.extend(reference_markers(self._selected_frames))
        self._frames_line = (
            "" if selected is None else references_line(selected.name, self._selected_frames)
        )
        self._markers = tuple(markers)
        self._notes = [overlay.note for overlay in overlays if overlay.note]
        self._cloud = self._latest_cloud(messages.latest(channels.POINT_CLOUD))
        self._problems = [
            *self.live.problems,
            *(overlay.problem for overlay in overlays if overlay.problem),
            *([self._cloud_problem] if self._cloud_problem else []),
        ]
        self.renderer.show(self._pose or self.default_pose, self.camera, self._markers, self._cloud)
        latest = self.renderer.frame(self._version)
        if latest is not None:
            image, self._version = latest
            np.multiply(image.ravel(), np.float32(1 / 255), out=self._buffer, casting="unsafe")
        if self.renderer.error:
            status = self.renderer.error
        elif self._pose is None:
            status = (
                f"waiting for {channels.ROBOT_STATE}: the model in its nominal stance at the origin"
            )
        else:
            status = (
                f"robot at ({self._pose.pelvis_position[0]:.2f}, "
                f"{self._pose.pelvis_position[1]:.2f}) m; {self.renderer.frames_rendered} frames, "
                f"last {1e3 * self.renderer.render_time_s:.0f} ms; drag to orbit/pan, wheel zooms"
            )
        dpg.set_value("twin-status", status)
        cloud = "" if self._cloud is None else f"point cloud: {len(self._cloud)} points drawn"
        lines = [*self._notes, self._frames_line, *self._problems, cloud]
        dpg.set_value("twin-overlays", "\n".join(line for line in lines if line))

    @staticmethod
    def _leaves(tree: BehaviorTree | None, selected: NodeState | None) -> list[NodeState]:
        """The selected leaf, then every executing one."""
        if tree is None:
            return []
        leaves = [selected] if selected is not None and selected.definition.is_leaf else []
        leaves += [
            leaf
            for leaf in tree.leaves()
            if isinstance(leaf, ActionNodeState) and leaf.is_executing and leaf is not selected
        ]
        return leaves

    def _latest_cloud(self, message: Any) -> TwinCloud | None:
        """The cloud to draw: one per message, at most ``MAX_DRAWN_POINTS`` (every k-th)."""
        if message is self._cloud_message:
            return self._cloud
        self._cloud_message = message
        self._cloud_problem = ""
        if message is None or message.num_points == 0:
            return None
        if message.frame_name not in WORLD_FRAMES:
            self._cloud_problem = (
                f"point cloud in frame '{message.frame_name}' is not drawn: only World clouds are"
            )
            return None
        stride = max(1, -(-message.num_points // MAX_DRAWN_POINTS))
        positions = np.column_stack([message.x, message.y, message.z])[::stride].astype(float)
        if message.colors_size == 3 * message.num_points:
            colors = np.frombuffer(bytes(message.colors_rgb), dtype=np.uint8).reshape(-1, 3)
            colors = colors[::stride].astype(np.float32) / 255.0
        else:
            colors = np.tile(np.array(CLOUD_RGB, dtype=np.float32), (len(positions), 1))
        return TwinCloud(int(message.utime), positions, colors)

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
            "overlays": list(self._notes),
            "problems": list(self._problems),
            "markers": [
                {"label": marker.label, "kind": marker.kind, "position": list(marker.position)}
                for marker in self._markers
            ],
            "selected_frames": [item.state() for item in self._selected_frames],
            "frames_line": self._frames_line,
            "cloud_points": 0 if self._cloud is None else len(self._cloud),
            "cloud_points_rendered": self.renderer.points_rendered,
        }
