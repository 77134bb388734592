"""``--snapshot``: the viewport as a PNG and what every panel shows as JSON."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

SCREENSHOT = "screenshot.png"
STATE = "state.json"


def write_state(folder: Path, state: dict[str, Any]) -> Path:
    """Write ``state.json`` atomically; return its path."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / STATE
    temporary = folder / f".{STATE}.tmp"
    temporary.write_text(json.dumps(state, indent=2, sort_keys=False) + "\n", encoding="utf-8")
    os.replace(temporary, path)
    return path
