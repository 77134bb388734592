"""Timeline seek time in a long log: the tree at any time from the newest keyframe, against
replaying the log's tree publications from the start (the baseline, measured in the same run).

A synthetic run (operator_ui.timeline.synthetic_run: door/DoorTraversal.json, 155 nodes, the
robot publishing at 30 Hz, an operator edit every 7 s, robot state and controller status at
30 Hz, a camera image with detections per second, two heartbeats twice a second) of --minutes is
written, indexed once, then seeks to random times are timed, and a forward scrub (steps of one
frame, 1/60 s); each seek builds the tree and reads what the twin, camera and plots panels draw
at that time (the latest robot state, camera image and detections, 30 s of controller status
thinned to 300, the heartbeats, the sampled rows).
Target: under 200 ms in a 30-minute log.
Wall and CPU time are both printed: on a shared machine the wall time includes waiting for a
core.
"""

from __future__ import annotations

import argparse
import copy
import json
import random
import statistics
import tempfile
import time
from pathlib import Path

from operator_ui.timeline.log_index import LogIndex
from operator_ui.timeline.log_messages import LogMessages
from operator_ui.timeline.synthetic_run import write_synthetic_run
from operator_ui.timeline.timeline import Timeline

from lcmtypes import channels

SEEKS = 30
SCRUB_STEPS = 30
BASELINE_SEEKS = 3
TARGET_MS = 200.0


def panels_read(messages: LogMessages) -> None:
    """Read what the twin, camera and plots panels draw (as their ``draw`` does)."""
    assert messages.latest(channels.ROBOT_STATE) is not None
    for channel in (channels.CAMERA_COLOR, channels.DETECTIONS):
        messages.latest(channel)
        messages.age_s(channel)
    assert messages.history[channels.CONTROLLER_STATUS] and messages.heartbeats
    messages.samples()


def main() -> None:
    parser = argparse.ArgumentParser(prog="bench timeline", description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=30.0, help="log length (default 30)")
    parser.add_argument("--json", action="store_true", help="one JSON object")
    args = parser.parse_args()
    duration_s = 60.0 * args.minutes
    rng = random.Random(0)
    with tempfile.TemporaryDirectory(prefix="bench-timeline-") as folder:
        path = Path(folder) / "run.lcmlog"
        start = time.perf_counter()
        write_synthetic_run(path, duration_s)
        write_s = time.perf_counter() - start
        start = time.perf_counter()
        index = LogIndex(path)
        index_s = time.perf_counter() - start
        timeline = Timeline(index)
        seek_ms, seek_cpu_ms, tree_cpu_ms = [], [], []
        for _ in range(SEEKS):
            at_s = rng.uniform(0.0, duration_s)
            start, start_cpu = time.perf_counter(), time.process_time()
            view = timeline.view(at_s)
            tree_cpu_ms.append(1000 * (time.process_time() - start_cpu))
            panels_read(view.messages)
            seek_ms.append(1000 * (time.perf_counter() - start))
            seek_cpu_ms.append(1000 * (time.process_time() - start_cpu))
            assert view.replica.tree is not None
        scrub_ms = []  # dragging the slider forward: a step of one frame (1/60 s) each
        at_s = rng.uniform(0.0, duration_s - 1.0)
        for step in range(SCRUB_STEPS):
            start = time.perf_counter()
            panels_read(timeline.view(at_s + step / 60).messages)
            scrub_ms.append(1000 * (time.perf_counter() - start))
        no_keyframes = copy.copy(index)
        no_keyframes.keyframes = []
        baseline = Timeline(no_keyframes)
        baseline_ms = []
        for _ in range(BASELINE_SEEKS):
            at_s = rng.uniform(duration_s / 2, duration_s)
            start = time.perf_counter()
            baseline.view(at_s)
            baseline_ms.append(1000 * (time.perf_counter() - start))
        row = {
            "log_minutes": args.minutes,
            "log_mb": round(path.stat().st_size / 1e6, 1),
            "tree_publications": len(index.publications),
            "keyframes": len(index.keyframes),
            "keyframe_mb": round(sum(len(k.data) for k in index.keyframes) / 1e6, 2),
            "events": len(index.events),
            "write_s": round(write_s, 1),
            "index_s": round(index_s, 1),
            "seek_median_ms": round(statistics.median(seek_ms), 1),
            "seek_max_ms": round(max(seek_ms), 1),
            "seek_cpu_median_ms": round(statistics.median(seek_cpu_ms), 1),
            "seek_cpu_max_ms": round(max(seek_cpu_ms), 1),
            "seek_cpu_tree_median_ms": round(statistics.median(tree_cpu_ms), 1),
            "seek_cpu_panels_median_ms": round(
                statistics.median(a - b for a, b in zip(seek_cpu_ms, tree_cpu_ms)), 1
            ),
            "scrub_step_median_ms": round(statistics.median(scrub_ms), 1),
            "replay_from_start_median_ms": round(statistics.median(baseline_ms), 1),
        }
    if args.json:
        print(json.dumps(row))
        return
    for key, value in row.items():
        print(f"{key:>28}: {value}")
    print(f"{'seek / replay from start':>28}: "
          f"{row['seek_median_ms'] / row['replay_from_start_median_ms']:.4f}")
    print(f"{'max seek / target':>28}: {row['seek_max_ms'] / TARGET_MS:.2f} "
          f"(target {TARGET_MS:.0f} ms)")


if __name__ == "__main__":
    main()
