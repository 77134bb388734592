"""Randomized simulator renders for training the segmentation net: images and class labels.

Doors of all four variants at random angles, distances, offsets and yaws, tables at random
heights and placements, under random lighting and colours, seen with random head angles; labels
come from the segmentation render (geom names), mapped to the learned classes.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterator
from typing import NamedTuple

import mujoco
import numpy as np
import numpy.typing as npt

from robot.model.door_latch import DOOR_HINGE_JOINT
from robot.model.segmentation_classes import SEGMENTATION_CLASSES
from robot.perception.segmentation_net import LEARNED_CLASSES
from robot.sim.camera_renderer import CameraRenderer, DepthNoise
from robot.sim.simulation import Simulation

# segmentation class index -> learned class index (classes the net does not know: background)
LABEL_MAP = np.array(
    [
        LEARNED_CLASSES.index(name) if name in LEARNED_CLASSES else 0
        for name in SEGMENTATION_CLASSES
    ],
    dtype=np.uint8,
)
_COLORED = ("door_panel", "door_frame", "door_lever", "table")


class TrainingRender(NamedTuple):
    """One training sample.

    Attributes:
        color: H x W x 3 RGB, uint8.
        depth_m: H x W depth, 0 where invalid, float32 [m].
        labels: H x W learned class index, uint8.
    """

    color: npt.NDArray[np.uint8]
    depth_m: npt.NDArray[np.float32]
    labels: npt.NDArray[np.uint8]


class _Scene:
    def __init__(self, sim: Simulation, width_px: int, height_px: int, seed: int) -> None:
        self.sim = sim
        model = sim.model
        self.renderer = CameraRenderer(
            model, width_px=width_px, height_px=height_px, noise=DepthNoise(), seed=seed
        )
        self.root = "door_frame" if sim.world == "door" else "table"
        self.root_id = model.body(self.root).id
        self.root_pos = model.body_pos[self.root_id].copy()
        self.rgba = model.geom_rgba.copy()
        self.mat_rgba = model.mat_rgba.copy()
        self.light = (model.light_diffuse.copy(), model.light_ambient.copy())
        self.groups = {
            name: [g for g in range(model.ngeom) if model.geom(g).name.startswith(name)]
            for name in _COLORED
        }

    def randomize(self, rng: np.random.Generator) -> None:
        sim, model, data = self.sim, self.sim.model, self.sim.data
        sim.reset()
        jitter = np.array([rng.uniform(-0.6, 0.9), rng.uniform(-0.5, 0.5), 0.0])
        if self.root == "table":
            jitter[0] = rng.uniform(-0.2, 0.9)
        model.body_pos[self.root_id] = self.root_pos + jitter
        yaw = rng.uniform(-0.4, 0.4)
        model.body_quat[self.root_id] = [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]
        if self.root == "door_frame":
            data.qpos[model.jnt_qposadr[model.joint(DOOR_HINGE_JOINT).id]] = (
                0.0 if rng.random() < 0.3 else rng.uniform(0.0, math.radians(95.0))
            )
        for joint, low, high in (("neck_pitch", -0.1, 0.5), ("neck_yaw", -0.35, 0.35)):
            data.qpos[model.jnt_qposadr[model.joint(joint).id]] = rng.uniform(low, high)
        scale = rng.uniform(0.6, 1.3)
        model.light_diffuse[:] = np.clip(self.light[0] * scale, 0.0, 1.0)
        model.light_ambient[:] = np.clip(self.light[1] + rng.uniform(-0.1, 0.2), 0.0, 1.0)
        model.geom_rgba[:] = self.rgba
        for geoms in self.groups.values():
            tint = np.clip(rng.uniform(0.55, 1.35, 3), 0.0, 1.5)
            for g in geoms:
                model.geom_rgba[g, :3] = np.clip(self.rgba[g, :3] * tint, 0.0, 1.0)
        model.mat_rgba[:] = np.clip(self.mat_rgba * rng.uniform(0.6, 1.4), 0.0, 1.0)
        mujoco.mj_forward(model, data)

    def render(self) -> TrainingRender:
        frame = self.renderer.render(self.sim.data)
        assert frame.segmentation is not None
        return TrainingRender(frame.color, frame.depth_m, LABEL_MAP[frame.segmentation])


def training_renders(
    count: int, seed: int, width_px: int = 320, height_px: int = 240
) -> Iterator[TrainingRender]:
    """``count`` randomized renders, the same for the same seed: 3 of 4 doors, 1 of 4 tables."""
    rng = np.random.default_rng(seed)
    scenes = [
        _Scene(Simulation("door", seed, hinge=h, opening=o), width_px, height_px, seed)
        for h, o in itertools.product(("LEFT", "RIGHT"), ("PUSH", "PULL"))
    ]
    scenes.append(_Scene(Simulation("table", seed, with_objects=True), width_px, height_px, seed))
    try:
        for index in range(count):
            scene = scenes[index % 4] if index % 4 != 3 else scenes[4 if index % 8 == 3 else 3]
            scene.randomize(rng)
            yield scene.render()
    finally:
        for scene in scenes:
            scene.renderer.close()
