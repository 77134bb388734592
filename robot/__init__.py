"""Robot-host processes: sim, estimation, control, perception, behavior execution, scene."""

from __future__ import annotations

import os

# MuJoCo fixes its GL backend at import, and the sim, scenarios and perception's training renders
# draw offscreen: EGL unless told otherwise, for every entry point under robot/
os.environ.setdefault("MUJOCO_GL", "egl")
