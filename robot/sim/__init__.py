"""The simulator: MuJoCo humanoid worlds, head-camera renders and the ``bin/sim`` LCM process."""

from __future__ import annotations

from robot.sim.camera_renderer import (
    NO_DEPTH_NOISE,
    CameraFrame,
    CameraRenderer,
    DepthNoise,
    intrinsics_from_fovy,
)
from robot.sim.sim_errors import CommandRejectedError, SimulationError
from robot.sim.simulation import Push, Simulation, utime_of

__all__ = [
    "NO_DEPTH_NOISE",
    "CameraFrame",
    "CameraRenderer",
    "CommandRejectedError",
    "DepthNoise",
    "Push",
    "SimulationError",
    "Simulation",
    "intrinsics_from_fovy",
    "utime_of",
]
