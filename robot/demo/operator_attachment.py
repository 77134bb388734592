"""The operator app beside an in-process demo: started, known running by its heartbeat, stopped."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from behaviors.errors import StackError
from lcmtypes import channels
from lcmtypes.connection import OPERATOR_LINK_URL_VARIABLE, open_lcm
from lcmtypes.guarded_edge import GuardedEdge
from robot.process.child_process import die_with_parent
from robot.process.virtual_display import VirtualDisplay

APP_MODULE = "operator_ui.app.operator_command"
STOP_TIMEOUT_S = 30.0
"""How long the app gets to write its snapshot and exit after SIGTERM [s]."""
RUN_UNTIL_STOPPED_S = 1e9
"""``--after`` for a snapshot taken when the app is stopped, not after a time [s]."""


class OperatorAttachmentError(StackError):
    """The operator app did not start, or it ended before it ran."""


class OperatorAttachment:
    """``bin/operator`` as a child process on the operator link, for ``bin/demo --ui``.

    It signs with the key the environment names (``HUMANOID_OPERATOR_KEY``, else the per-user
    file), as the demo's bridge verifies. With no ``DISPLAY`` it runs on a private Xvfb that
    nobody sees, which is only of use with a snapshot. With ``snapshot`` the app writes
    ``screenshot.png`` and ``state.json`` there when it is stopped.

    Args:
        link_url: the operator link.
        snapshot: the folder for the app's snapshot at ``stop``; None: none.
        env: the app's environment (default: this process's).
        layout: the app's layout file; None: the per-user one.
    """

    def __init__(
        self,
        link_url: str,
        snapshot: Path | None = None,
        env: dict[str, str] | None = None,
        layout: Path | None = None,
    ) -> None:
        self.link_url = link_url
        self.snapshot = snapshot
        self.env = dict(os.environ if env is None else env)
        self.layout = layout
        self.virtual_display: VirtualDisplay | None = None
        self.process: subprocess.Popen[bytes] | None = None

    def start(self) -> str:
        """Start the app; returns the display it is on, saying when it is a virtual one.

        Raises:
            NoVirtualDisplayError: no DISPLAY, and Xvfb is missing or did not start.
        """
        display = self.env.get("DISPLAY")
        where = f"display {display}"
        if not display:
            self.virtual_display = VirtualDisplay()
            display = self.env["DISPLAY"] = self.virtual_display.name
            where = f"virtual display {display} (no DISPLAY was set: nobody sees it)"
        args = [sys.executable, "-m", APP_MODULE]
        if self.layout is not None:
            args += ["--layout", str(self.layout)]
        if self.snapshot is not None:
            args += ["--snapshot", str(self.snapshot), "--after", f"{RUN_UNTIL_STOPPED_S:g}"]
        self.env[OPERATOR_LINK_URL_VARIABLE] = self.link_url
        self.process = subprocess.Popen(
            args, env=self.env, stdin=subprocess.DEVNULL, preexec_fn=die_with_parent
        )
        return where

    def running(self) -> bool:
        """Whether the app process is still there."""
        return self.process is not None and self.process.poll() is None

    def wait_running(
        self, timeout_s: float, monotonic: Callable[[], float] = time.monotonic
    ) -> None:
        """Wait for the app's first HEARTBEAT on the link (its own pid, this host).

        Raises:
            OperatorAttachmentError: it exited first, or no heartbeat came in ``timeout_s``.
        """
        assert self.process is not None, "start the app first"
        edge = GuardedEdge(open_lcm(self.link_url))
        heard: list[Any] = []
        app = (self.process.pid, socket.gethostname())

        def on_heartbeat(channel: str, message: Any) -> None:
            if (message.pid, message.hostname) == app:
                heard.append(message)

        subscription = edge.subscribe(channels.HEARTBEAT, on_heartbeat)
        try:
            deadline_s = monotonic() + timeout_s
            while not heard:
                code = self.process.poll()
                if code is not None:
                    raise OperatorAttachmentError(
                        f"the operator app exited with status {code} before it ran (see its "
                        "output above)"
                    )
                if monotonic() > deadline_s:
                    raise OperatorAttachmentError(
                        f"the operator app sent no heartbeat on {self.link_url} within "
                        f"{timeout_s:g} s"
                    )
                edge.handle_timeout(100)
        finally:
            edge.unsubscribe(subscription)

    def stop(
        self,
        while_waiting: Callable[[], None] = lambda: time.sleep(0.05),
        monotonic: Callable[[], float] = time.monotonic,
    ) -> bool:
        """Stop the app (it writes its snapshot first) and the virtual display.

        Args:
            while_waiting: called until the app has exited (e.g. a robot step, so that the app
                still sees the robot in its snapshot); it must return within a second.
            monotonic: the clock of the wait [s].

        Returns:
            Whether the snapshot asked for is there (True when none was asked for).
        """
        if self.process is not None and self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            deadline_s = monotonic() + STOP_TIMEOUT_S
            while self.process.poll() is None and monotonic() < deadline_s:
                while_waiting()
            if self.process.poll() is None:
                self.process.kill()
            self.process.wait()
        if self.virtual_display is not None:
            self.virtual_display.close()
            self.virtual_display = None
        if self.snapshot is None:
            return True
        return (self.snapshot / "state.json").is_file()
