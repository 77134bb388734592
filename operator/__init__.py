"""The operator app (imported as operator_ui); MuJoCo's twin renders offscreen with EGL."""

from __future__ import annotations

import os

# MuJoCo fixes its GL backend at import, and the twin renders offscreen: EGL unless told otherwise
os.environ.setdefault("MUJOCO_GL", "egl")
