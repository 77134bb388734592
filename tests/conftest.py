"""Settings every test process needs before any test module is imported."""

from __future__ import annotations

import os

# MuJoCo fixes its GL backend when first imported; offscreen rendering here needs EGL
os.environ.setdefault("MUJOCO_GL", "egl")
