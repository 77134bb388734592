"""The plots panel (ImPlot, rolling 30 s): sync rate and losses, clock offset, QP, capture point."""

from __future__ import annotations

from collections import deque
from typing import Any

import dearpygui.dearpygui as dpg
from operator_ui.app import window_tags
from operator_ui.app.message_inbox import HISTORY_S
from operator_ui.panels.panel import Panel

from lcmtypes import channels

SAMPLE_PERIOD_S = 0.2
PLOTS = (
    ("sync", "Sync [msg/s], lost", ("received per s", "lost (total)")),
    ("clock", "Clock offset change [ms] with error bound", ("offset", "- bound", "+ bound")),
    ("qp", "Controller [ms]", ("QP solve", "tick")),
    ("capture", "Capture point error [m]", ("|desired - actual|",)),
    ("rates", "Process rates [Hz]", ("behavior", "controller or kinematic robot")),
)


class PlotsPanel(Panel):
    """Rolling plots; the sync and clock series are sampled here every 0.2 s, the controller's
    come from the inbox's history. Sync bytes are not plotted: the replica link does not count
    them."""

    tag = window_tags.PLOTS
    title = "Plots"

    def __init__(self, ui: Any) -> None:
        super().__init__(ui)
        self._samples: deque[tuple[float, ...]] = deque()
        self._last_sample_s = -1e9
        self._last_received = 0

    def build_content(self) -> None:
        for key, title, series in PLOTS:
            with dpg.plot(label=title, height=150, width=-1, tag=f"plot-{key}"):
                dpg.add_plot_legend()
                dpg.add_plot_axis(dpg.mvXAxis, label="s", tag=f"plot-{key}-x")
                with dpg.plot_axis(dpg.mvYAxis, tag=f"plot-{key}-y"):
                    for index, name in enumerate(series):
                        dpg.add_line_series([], [], label=name, tag=f"plot-{key}-{index}")

    def _sample(self, now_s: float) -> None:
        if now_s - self._last_sample_s < SAMPLE_PERIOD_S:
            return
        statistics = self.ui.client.replica.statistics
        elapsed_s = now_s - self._last_sample_s
        rate = (statistics.received - self._last_received) / elapsed_s if elapsed_s < 1 else 0.0
        self._last_sample_s, self._last_received = now_s, statistics.received
        pinger = self.ui.client.link.pinger
        offset_ms = bound_ms = float("nan")
        if pinger is not None and pinger.estimator.sample_count:
            estimate = pinger.estimator.estimate(now_s)
            offset_ms, bound_ms = 1e3 * estimate.offset_s, 1e3 * estimate.error_bound_s
        beats = self.ui.inbox.heartbeats
        behavior = beats.get("behavior", (None, 0.0))[0]
        controller = (beats.get("controller") or beats.get("kinematic-robot") or (None, 0.0))[0]
        self._samples.append(
            (
                now_s,
                rate,
                float(statistics.lost),
                offset_ms,
                bound_ms,
                behavior.rate_hz if behavior is not None else float("nan"),
                controller.rate_hz if controller is not None else float("nan"),
            )
        )
        while self._samples and now_s - self._samples[0][0] > HISTORY_S:
            self._samples.popleft()

    def draw(self) -> None:
        messages = self.ui.messages()
        if messages is self.ui.inbox:
            now_s = self.ui.monotonic()
            self._sample(now_s)
            samples = list(self._samples)
        else:  # the timeline's log, up to its time
            now_s, samples = messages.monotonic(), messages.samples()
        times = [sample[0] - now_s for sample in samples]
        column: list[Any] = list(zip(*samples)) if samples else [[]] * 7
        self._set("sync", 0, times, column[1])
        self._set("sync", 1, times, column[2])
        # the offset itself is the two clocks' difference (large); its change is what matters
        first = next((value for value in column[3] if value == value), 0.0)
        offset = [value - first for value in column[3]]
        bound = column[4]
        self._set("clock", 0, times, offset)
        self._set("clock", 1, times, [o - b for o, b in zip(offset, bound)])
        self._set("clock", 2, times, [o + b for o, b in zip(offset, bound)])
        self._set("rates", 0, times, column[5])
        self._set("rates", 1, times, column[6])
        history = messages.history.get(channels.CONTROLLER_STATUS, ())
        status_times = [time_s - now_s for time_s, _ in history]
        self._set("qp", 0, status_times, [1e3 * m.qp_solve_time_s for _, m in history])
        self._set("qp", 1, status_times, [1e3 * m.tick_compute_time_s for _, m in history])
        self._set(
            "capture",
            0,
            status_times,
            [
                (
                    (m.capture_point_desired.x - m.capture_point_actual.x) ** 2
                    + (m.capture_point_desired.y - m.capture_point_actual.y) ** 2
                )
                ** 0.5
                for _, m in history
            ],
        )
        for key, _title, _series in PLOTS:
            dpg.set_axis_limits(f"plot-{key}-x", -HISTORY_S, 0.0)
            dpg.fit_axis_data(f"plot-{key}-y")

    def _set(self, key: str, index: int, times: list[float], values: Any) -> None:
        dpg.set_value(f"plot-{key}-{index}", [list(times), list(values)])

    def state(self) -> dict[str, Any]:
        return {
            f"{key}/{name}": len(dpg.get_value(f"plot-{key}-{index}")[0])
            for key, _title, series in PLOTS
            for index, name in enumerate(series)
        }
