"""Renders the twin with MuJoCo on its own thread (EGL), and never touches Dear PyGui."""

from __future__ import annotations

import threading
import time
from typing import Any

import mujoco
import numpy as np
from operator_ui.twin.twin_pose import Marker, OrbitCamera, RobotPose, TwinCloud

from robot.model.worlds import build_world

POINT_HALF_SIZE_M = 0.01
"""Half the edge of the small cube each cloud point is drawn as [m]."""
GEOM_TYPES = {
    "sphere": mujoco.mjtGeom.mjGEOM_SPHERE,
    "box": mujoco.mjtGeom.mjGEOM_BOX,
    "arrow": mujoco.mjtGeom.mjGEOM_ARROW,
}
MAX_GEOMS = 4000
"""The scene's room for geoms: the robot and world (a few hundred), markers and points."""


class TwinRenderer:
    """A render thread that draws the latest pose when it changes and hands out the image.

    MuJoCo's renderer fails on the UI thread (EGL_BAD_ACCESS, see DESIGN §12), so the model,
    data and renderer live on this thread only. ``show`` and ``frame`` are the only calls
    from other threads; both go through one lock.

    Args:
        width_px: image width [px].
        height_px: image height [px].
    """

    def __init__(self, width_px: int = 480, height_px: int = 320) -> None:
        self.width_px, self.height_px = width_px, height_px
        self._lock = threading.Lock()
        self._wanted: tuple[RobotPose | None, OrbitCamera, tuple[Marker, ...]] = (
            None,
            OrbitCamera(),
            (),
        )
        self._wanted_cloud: TwinCloud | None = None
        self._wanted_version = 0
        self._changed = threading.Event()
        self._image: np.ndarray | None = None
        self._image_version = 0  # images rendered so far: the first is 1, newer than 0
        self.error = ""
        self.frames_rendered = 0
        self.render_time_s = 0.0
        self.points_rendered = 0  # cloud points in the newest image
        self._stopping = False
        self._thread = threading.Thread(target=self._run, name="twin-renderer", daemon=True)

    def show(
        self,
        pose: RobotPose,
        camera: OrbitCamera,
        markers: tuple[Marker, ...],
        cloud: TwinCloud | None = None,
    ) -> None:
        """Ask for a frame of this pose, camera, markers and cloud (rendered on change)."""
        if not self._thread.is_alive() and not self._stopping and not self.error:
            self._thread.start()  # first use: after the UI is up
        with self._lock:
            if (pose, camera, markers) == self._wanted and cloud is self._wanted_cloud:
                return
            self._wanted = (pose, camera, markers)
            self._wanted_cloud = cloud
            self._wanted_version += 1
        self._changed.set()

    def frame(self, after_version: int) -> tuple[np.ndarray, int] | None:
        """The newest image (height x width x 3, uint8) if newer than ``after_version``.

        Versions count rendered images from 1, so ``frame(0)`` returns the first one.
        """
        with self._lock:
            if self._image is None or self._image_version <= after_version:
                return None
            return self._image, self._image_version

    def close(self) -> None:
        """Stop the thread."""
        self._stopping = True
        self._changed.set()
        if self._thread.is_alive():
            self._thread.join(5)

    def _run(self) -> None:
        try:
            model = mujoco.MjModel.from_xml_string(build_world("flat"))
            model.vis.global_.offwidth = max(model.vis.global_.offwidth, self.width_px)
            model.vis.global_.offheight = max(model.vis.global_.offheight, self.height_px)
            data = mujoco.MjData(model)
            renderer = mujoco.Renderer(
                model, height=self.height_px, width=self.width_px, max_geom=MAX_GEOMS
            )
            renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
            renderer.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = False
        except Exception as error:  # noqa: BLE001 - no GL here: the panel says why
            self.error = f"the twin cannot render: {type(error).__name__}: {error}"
            return
        addresses = {
            model.joint(index).name: int(model.jnt_qposadr[index]) for index in range(model.njnt)
        }
        rendered_version = -1
        while not self._stopping:
            self._changed.wait(0.5)
            self._changed.clear()
            with self._lock:
                pose, camera, markers = self._wanted
                cloud = self._wanted_cloud
                version = self._wanted_version
            if version == rendered_version or pose is None or self._stopping:
                continue  # nothing new, or nothing asked for yet
            start_s = time.perf_counter()
            image = self._render(model, data, renderer, addresses, pose, camera, markers, cloud)
            with self._lock:
                self._image = image
                self._image_version += 1
            rendered_version = version
            self.points_rendered = 0 if cloud is None else len(cloud)
            self.frames_rendered += 1
            self.render_time_s = time.perf_counter() - start_s
        renderer.close()

    @staticmethod
    def _render(
        model: Any,
        data: Any,
        renderer: Any,
        addresses: dict[str, int],
        pose: RobotPose,
        camera: OrbitCamera,
        markers: tuple[Marker, ...],
        cloud: TwinCloud | None,
    ) -> np.ndarray:
        base = addresses["floating_base"]
        data.qpos[base : base + 3] = pose.pelvis_position
        data.qpos[base + 3 : base + 7] = pose.pelvis_orientation
        for name, angle in pose.joint_positions.items():
            address = addresses.get(name)
            if address is not None:
                data.qpos[address] = angle
        mujoco.mj_kinematics(model, data)
        view = mujoco.MjvCamera()
        view.type = mujoco.mjtCamera.mjCAMERA_FREE
        view.azimuth, view.elevation, view.distance = (
            camera.azimuth_deg,
            camera.elevation_deg,
            camera.distance_m,
        )
        view.lookat[:] = camera.lookat
        renderer.update_scene(data, camera=view)
        scene = renderer.scene
        for marker in markers:
            if scene.ngeom >= scene.maxgeom:
                break
            mujoco.mjv_initGeom(
                scene.geoms[scene.ngeom],
                GEOM_TYPES[marker.kind],
                np.array(marker.size, dtype=float),
                np.array(marker.position, dtype=float),
                np.array(marker.rotation, dtype=float),
                np.array(marker.rgba, dtype=np.float32),
            )
            scene.ngeom += 1
        if cloud is not None:
            size = np.full(3, POINT_HALF_SIZE_M)
            rotation = np.eye(3).ravel()
            rgba = np.ones(4, dtype=np.float32)
            for position, color in zip(cloud.positions, cloud.colors):
                if scene.ngeom >= scene.maxgeom:
                    break
                rgba[:3] = color
                mujoco.mjv_initGeom(
                    scene.geoms[scene.ngeom],
                    mujoco.mjtGeom.mjGEOM_BOX,
                    size,
                    position,
                    rotation,
                    rgba,
                )
                scene.ngeom += 1
        return renderer.render().copy()
