"""A private X display (Xvfb) for a GUI process on a machine without a screen."""

from __future__ import annotations

import os
import shutil
import subprocess

from behaviors.errors import StackError
from robot.process.child_process import die_with_parent


class NoVirtualDisplayError(StackError):
    """Xvfb is not installed, or it did not start."""


class VirtualDisplay:
    """Xvfb on a display number it picks itself (``-displayfd``), stopped by ``close``.

    Args:
        width_px: screen width [px].
        height_px: screen height [px].

    Raises:
        NoVirtualDisplayError: Xvfb is missing (``apt-get install xvfb``) or did not start.
    """

    def __init__(self, width_px: int = 1600, height_px: int = 900) -> None:
        if shutil.which("Xvfb") is None:
            raise NoVirtualDisplayError("Xvfb is not installed (apt-get install xvfb)")
        read, write = os.pipe()
        self._server = subprocess.Popen(
            [
                "Xvfb",
                "-displayfd",
                str(write),
                "-screen",
                "0",
                f"{width_px}x{height_px}x24",
                "-nolisten",
                "tcp",
            ],
            pass_fds=(write,),
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            preexec_fn=die_with_parent,
        )
        os.close(write)
        with os.fdopen(read) as stream:
            number = stream.readline().strip()
        if not number:
            self.close()
            raise NoVirtualDisplayError("Xvfb did not start")
        self.name = f":{number}"  # the value for DISPLAY

    def close(self) -> None:
        """Stop the server."""
        if self._server.poll() is None:
            self._server.terminate()
            try:
                self._server.wait(10)
            except subprocess.TimeoutExpired:
                self._server.kill()
                self._server.wait()
