"""Where the docked layout lives: the committed default, and the per-user file it is copied to."""

from __future__ import annotations

import os
import shutil
from collections.abc import Callable
from pathlib import Path

DEFAULT_LAYOUT = Path(__file__).with_name("default_layout.ini")
"""The seed layout: every window docked (Dear PyGui has no dock-builder API, so it is a file)."""


def user_layout_path() -> Path:
    """The per-user layout: ``$XDG_CONFIG_HOME/humanoid-behavior-stack/operator-layout.ini``."""
    config = os.environ.get("XDG_CONFIG_HOME") or str(Path.home() / ".config")
    return Path(config) / "humanoid-behavior-stack" / "operator-layout.ini"


class LayoutFiles:
    """The layout file the app reads at start and writes as the operator rearranges panels.

    Args:
        path: the user's layout file (created from the default when missing).
        default: the default layout.
    """

    def __init__(self, path: Path | None = None, default: Path = DEFAULT_LAYOUT) -> None:
        self.path = path or user_layout_path()
        self.default = default

    def prepare(self) -> Path:
        """The file to start from: the user's, made from the default when there is none."""
        if not self.path.is_file():
            self.reset()
        return self.path

    def reset(self) -> None:
        """Put the default layout in the user's file."""
        self.path.parent.mkdir(parents=True, exist_ok=True)
        temporary = self.path.with_name(f".{self.path.name}.tmp")
        shutil.copyfile(self.default, temporary)
        os.replace(temporary, self.path)

    def save(self, write: Callable[[str], None]) -> None:
        """Write the current layout atomically with ``write(path)`` (Dear PyGui's saver)."""
        self.path.parent.mkdir(parents=True, exist_ok=True)
        temporary = self.path.with_name(f".{self.path.name}.tmp")
        write(str(temporary))
        if temporary.is_file():
            os.replace(temporary, self.path)
