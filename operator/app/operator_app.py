"""The operator app: Dear PyGui on one thread, each frame the local work of the replica's tick."""

from __future__ import annotations

import os
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import dearpygui.dearpygui as dpg
from operator_ui.app import dock_background, window_tags
from operator_ui.app.app_context import AppContext
from operator_ui.app.connection_status import connection_status
from operator_ui.app.docked_windows import docked_windows
from operator_ui.app.layout_files import LayoutFiles
from operator_ui.app.link_standing import link_standing
from operator_ui.app.message_inbox import MessageInbox
from operator_ui.app.snapshot_writer import SCREENSHOT, write_state
from operator_ui.client.behavior_client import BehaviorClient
from operator_ui.panels.behavior_tree_panel import BehaviorTreePanel
from operator_ui.panels.camera_panel import CameraPanel
from operator_ui.panels.execution_toolbar import ExecutionToolbar
from operator_ui.panels.inspector_panel import InspectorPanel
from operator_ui.panels.logs_panel import LogsPanel
from operator_ui.panels.menu_bar import MenuBar
from operator_ui.panels.node_library_dialog import NodeLibraryDialog
from operator_ui.panels.panel import Panel
from operator_ui.panels.plots_panel import PlotsPanel
from operator_ui.panels.scene_panel import ScenePanel
from operator_ui.panels.system_panel import SystemPanel
from operator_ui.panels.teleop_panel import TeleopPanel
from operator_ui.panels.timeline_panel import TimelinePanel
from operator_ui.panels.twin_panel import TwinPanel
from operator_ui.twin.twin_renderer import TwinRenderer

from behaviors.errors import StackError
from behaviors.io.behavior_library import BehaviorLibrary
from lcmtypes.heartbeat_publisher import HeartbeatPublisher

PROCESS_NAME = "operator"
"""The app's name in its HEARTBEAT."""

VIEWPORT_SIZE = (1600, 900)
DEFAULT_TABS = (
    window_tags.EXECUTION,
    window_tags.TWIN,
    window_tags.PLOTS,
    window_tags.INSPECTOR,
    window_tags.BEHAVIOR_TREE,
)
"""The tab of each dock brought forward in the default layout."""
LAYOUT_SAVE_PERIOD_S = 2.0
DOCK_CHECK_PERIOD_S = 0.5
"""How often the app reads which windows are docked (their background is left out)."""
RESET_FLUSH_S = 1.0
DRAIN_LIMIT = 5000
"""Most messages handled between two frames (a flood cannot stall the UI)."""
SCREENSHOT_FRAMES = 30
"""Frames to wait for the screenshot file (Dear PyGui writes it after the next frame)."""


class NoDisplayError(RuntimeError):
    """There is no X display: Dear PyGui would abort the process when showing its viewport."""


class OperatorApp:
    """The operator app over an operator replica.

    Every frame is the local work of the replica loop's tick: the panels read the replica,
    Dear PyGui renders, then the callback queue runs, so every edit happens on this one thread
    between merging and publishing. The UI holds no copy of the tree.

    Like every process, the app publishes its HEARTBEAT (2 Hz, name ``operator``) where it
    talks: on the operator link, for ``bin/launch operator``, other apps' system panels and
    its own. It goes unsigned and the robot's bridge does not take it in: the robot needs no
    operator, and it already hears each operator's signed replica on BEHAVIOR_TREE. Its health
    is degraded while frames run slower than the sync rate or the robot refuses the app.

    Args:
        lc: the LCM handle: the operator link (the robot's network for a robot run without
            its bridge).
        library: where files are loaded from and saved to.
        layout: the layout files.
        monotonic: the local clock [s].
        restart: starts the app again (after *Reset layout*); by default it just stops.
        key: the operator link's key: everything the app sends is signed with it; None sends
            plain messages, which the robot's bridge refuses (the menu bar says so).
    """

    def __init__(
        self,
        lc: Any,
        library: BehaviorLibrary,
        layout: LayoutFiles,
        monotonic: Callable[[], float] = time.monotonic,
        restart: Callable[[], None] = lambda: None,
        key: bytes | None = None,
    ) -> None:
        self.client = BehaviorClient(lc, monotonic, key=key)
        self.inbox = MessageInbox(self.client.link.edge, monotonic)
        self.ui = AppContext.create(self.client, self.inbox, library, monotonic)
        self.layout = layout
        self.monotonic = monotonic
        self.restart = restart
        self.client.loop.local_work = lambda _replica: self.frame()
        self.heartbeat = HeartbeatPublisher(
            self.client.link.edge, PROCESS_NAME, 1.0 / self.client.loop.period_s
        )
        self._reported_error = ""
        self.panels: list[Panel] = []
        self.frames = 0
        self.frame_times_s: list[float] = []
        self.started_s = monotonic()
        self.first_frame_after_s: float | None = None
        self.robot_heard_after_s: float | None = None
        self.mirrored_after_s: float | None = None
        self._built = False
        self._last_layout_save_s = monotonic()
        self._select_path: str | None = None
        self.dock_background_problem = ""

    # ------------------------------------------------------------------ UI lifetime

    def build(self) -> None:
        """Create the Dear PyGui context, the viewport and every panel."""
        if not os.environ.get("DISPLAY"):
            raise NoDisplayError(
                "no X display (DISPLAY is unset): run under a display, or headless with "
                "`xvfb-run -a bin/operator ...`"
            )
        dpg.create_context()
        dpg.configure_app(
            manual_callback_management=True,
            docking=True,
            docking_space=True,
            init_file=str(self.layout.prepare()),
        )
        width, height = VIEWPORT_SIZE
        dpg.create_viewport(title="Operator", width=width, height=height, x_pos=0, y_pos=0)
        self.twin = TwinRenderer()
        self.tree_panel = BehaviorTreePanel(self.ui)
        self.timeline_panel = TimelinePanel(self.ui)
        self.panels = [
            self.tree_panel,
            ExecutionToolbar(self.ui),
            InspectorPanel(self.ui),
            CameraPanel(self.ui),
            PlotsPanel(self.ui),
            LogsPanel(self.ui),
            SystemPanel(self.ui),
            ScenePanel(self.ui),
            TwinPanel(self.ui, self.twin),
            TeleopPanel(self.ui),
            self.timeline_panel,
        ]
        self.menu = MenuBar(self.ui, self.panels, self.tree_panel.mark_saved)
        self.library_dialog = NodeLibraryDialog(self.ui)
        for panel in self.panels:
            panel.build()
        self.menu.build()
        self.library_dialog.build()
        dpg.setup_dearpygui()
        dpg.show_viewport()
        self.dock_background_problem = dock_background.install()
        self.docked_backgrounds = dock_background.DockedBackgrounds(
            [panel.tag for panel in self.panels]
        )
        handle, probe = tempfile.mkstemp(prefix="operator-docking-", suffix=".ini")
        os.close(handle)
        self._dock_probe = Path(probe)
        self._last_dock_check_s = -1e9
        self._built = True
        if self.layout.fresh:
            dpg.render_dearpygui_frame()  # docking happens on the first frame
            for tag in DEFAULT_TABS:
                dpg.focus_item(tag)

    def teardown(self) -> None:
        """Save the layout and destroy the UI (the replica stays)."""
        if self._built:
            self.save_layout()
            dpg.destroy_context()
            self._built = False
            self.twin.close()
            self._dock_probe.unlink(missing_ok=True)

    def save_layout(self) -> None:
        """Write the current docking layout to the user's file."""
        self.layout.save(dpg.save_init_file)

    def reset_layout(self) -> None:
        """Put the default layout in the user's file and start the app again on it.

        Dear PyGui reads the layout only when a context starts, and a second context in one
        process corrupted its heap here (2.3.1), so the app restarts itself. Edits still on
        their way are given up to a second to reach the robot first; the restarted app mirrors
        the robot again within a second.
        """
        deadline_s = self.monotonic() + RESET_FLUSH_S
        while self.ui.pending.any_pending() and self.monotonic() < deadline_s:
            self.step()
        dpg.destroy_context()  # it writes the current layout; the default replaces it next
        self._built = False
        self.twin.close()
        self._dock_probe.unlink(missing_ok=True)
        self.layout.reset()
        self.restart()

    # ------------------------------------------------------------------ frames

    def frame(self) -> None:
        """Draw every panel from the replica, render, then run the queued callbacks."""
        start_s = time.perf_counter()
        self.ui.pending.update()
        tree = self.client.replica.tree
        if self._select_path is not None and tree is not None:
            try:
                self.ui.view.selected_id = tree.find(self._select_path).id
                self._select_path = None
            except StackError:
                pass  # not here yet (or the robot's tree has no such node): keep looking
        self.menu.draw()
        for panel in self.panels:
            if not panel.shown():
                panel.hidden()
            elif panel.draws_while_hidden or panel.visible():
                panel.draw()
        self.library_dialog.draw()
        dpg.render_dearpygui_frame()
        dpg.run_callbacks(dpg.get_callback_queue())
        self.frames += 1
        self.frame_times_s.append(time.perf_counter() - start_s)
        if self.first_frame_after_s is None:
            self.first_frame_after_s = self.monotonic() - self.started_s
        if self.robot_heard_after_s is None and self.client.robot_snapshot is not None:
            self.robot_heard_after_s = self.monotonic() - self.started_s
        if self.mirrored_after_s is None and self.client.synced():
            self.mirrored_after_s = self.monotonic() - self.started_s
        del self.frame_times_s[:-1000]
        if self.ui.view.reset_layout_requested:
            self.ui.view.reset_layout_requested = False
            self.reset_layout()
        elif self.monotonic() - self._last_layout_save_s >= LAYOUT_SAVE_PERIOD_S:
            self._last_layout_save_s = self.monotonic()
            self.save_layout()
        if self._built and self.monotonic() - self._last_dock_check_s >= DOCK_CHECK_PERIOD_S:
            self._last_dock_check_s = self.monotonic()
            self.check_docking()

    def check_docking(self) -> None:
        """Leave out the background of the windows docked now (a floating one keeps it)."""
        dpg.save_init_file(str(self._dock_probe))
        self.docked_backgrounds.update(docked_windows(self._dock_probe.read_text()))

    def running(self) -> bool:
        """Whether the viewport is open and nobody asked to quit."""
        return self._built and dpg.is_dearpygui_running() and not self.ui.view.quit_requested

    def run(
        self, duration_s: float | None = None, stop: Callable[[], bool] = lambda: False
    ) -> None:
        """Tick (sync, frame, publish) until the window closes, ``stop()``, or ``duration_s``."""
        end_s = None if duration_s is None else self.monotonic() + duration_s
        while self.running() and not stop() and (end_s is None or self.monotonic() < end_s):
            self.step()

    def step(self) -> None:
        """One tick: take every message already here, then sync, frame, publish and beat."""
        self.drain()
        snapshot = self.client.loop.step()
        error = link_standing(self.client).text()
        if error != self._reported_error:
            self.heartbeat.error(error)
            self._reported_error = error
        self.heartbeat.iteration(self.monotonic(), snapshot.utime)

    def drain(self) -> int:
        """Handle the messages waiting now, without waiting for more.

        The loop handles LCM only while it waits for the next tick; a frame slower than the
        tick period leaves no wait, so without this the socket would fill and drop.
        """
        handled = 0
        while handled < DRAIN_LIMIT and self.client.link.lc.handle_timeout(0) > 0:
            handled += 1
        return handled

    def select_when_synced(self, path: str) -> None:
        """Select the node at ``path`` as soon as the tree holds it."""
        self._select_path = path

    def selection_pending(self) -> bool:
        """Whether the robot's whole tree, or the node ``select_when_synced`` names, is not here."""
        return self._select_path is not None or not self.client.synced()

    # ------------------------------------------------------------------ snapshot

    def state(self) -> dict[str, Any]:
        """What the app shows: panels, connection, tree rows, inspector, toolbar."""
        for panel in self.panels:  # a panel behind a tab reports what it would show
            if panel.shown() and not panel.draws_while_hidden and not panel.visible():
                panel.draw()
        times = sorted(self.frame_times_s)
        return {
            "frames": self.frames,
            "frame_time_ms": {
                "median": 1e3 * times[len(times) // 2] if times else None,
                "p99": 1e3 * times[int(len(times) * 0.99)] if times else None,
            },
            # seconds from the app's start to its first frame, to the first frame after a robot
            # message came, and to the first one drawn with the robot's whole tree and status
            # mirrored (None: not yet)
            "startup": {
                "first_frame_after_s": self.first_frame_after_s,
                "robot_heard_after_s": self.robot_heard_after_s,
                "mirrored_after_s": self.mirrored_after_s,
            },
            "panels": {
                panel.title: {
                    "tag": panel.tag,
                    "shown": panel.shown(),
                    "visible": panel.visible(),
                    # x, y, width, height in the viewport [px]
                    "rect": [
                        *dpg.get_item_state(panel.tag)["pos"],
                        *dpg.get_item_state(panel.tag)["rect_size"],
                    ],
                }
                for panel in self.panels
            },
            "connection": connection_status(self.client, self.monotonic()).as_json(),
            "operator_link": link_standing(self.client).as_json(),
            # why the dock space still fills the viewport under the docked windows ("" if not)
            "dock_background_problem": self.dock_background_problem,
            # windows docked in the dock space, drawn without a background of their own
            "docked_without_background": sorted(self.docked_backgrounds.docked),
            "menu": self.menu.state(),
            "selected": self.ui.view.selected_id,
            **{type(panel).__name__: panel.state() for panel in self.panels},
        }

    def snapshot(self, folder: Path) -> None:
        """Write ``screenshot.png`` (the whole viewport) and ``state.json`` into ``folder``."""
        folder.mkdir(parents=True, exist_ok=True)
        screenshot = folder / SCREENSHOT
        screenshot.unlink(missing_ok=True)
        self.step()
        dpg.output_frame_buffer(file=str(screenshot))
        for _ in range(SCREENSHOT_FRAMES):
            self.step()
            if screenshot.is_file() and screenshot.stat().st_size > 0:
                break
        write_state(folder, self.state())
