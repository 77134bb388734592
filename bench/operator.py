"""Operator app frame time for trees of 50, 500 and 2000 nodes with live sync, against an empty
viewport measured in the same run.

Each case runs in its own process (a fresh Dear PyGui context and twin thread) under the
display in DISPLAY, or a private Xvfb started for the run. The app runs every panel; a robot
replica in the same process on memq:// executes its leaves one after another (each tick one
leaf's status changes), so every frame merges live status. The frame time is the app's whole
local work: draw every panel, render, run callbacks. A ROBOT_STATE that moves every frame keeps
the 3D twin's render thread busy; its rate is the frames it finished per second of the run.

``--panels`` also prices the big panels at 500 nodes in CPU time of the app's thread (the
in-process robot's tick included, the same in every case) with ``LP_NUM_THREADS=0``, so that
llvmpipe rasterizes on that thread: all panels, then each one hidden in turn, then none. The
clock grows with whatever else the machine runs; CPU time much less, so these figures compare
across runs on a shared machine.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

SIZES = (50, 500, 2000)
FRAMES = 90
WARMUP_FRAMES = 10
TARGET_MS = 16.0
TWIN_TARGET_HZ = 10.0
PANEL_FRAMES = 40
PANEL_CASES = ("BEHAVIOR_TREE", "INSPECTOR", "TWIN", "PLOTS")
"""The panels ``--panels`` prices one by one (window tags' names)."""
WINDOW_NAMES = (
    "BEHAVIOR_TREE",
    "INSPECTOR",
    "EXECUTION",
    "LOGS",
    "SYSTEM",
    "PLOTS",
    "SCENE",
    "CAMERA",
    "TWIN",
    "TELEOP",
    "TIMELINE",
)


def tree_of(nodes: int) -> Any:
    """Sequences of ten leaves (waits and neck actions), about ``nodes`` nodes in all."""
    from behaviors.registry.node_registry import by_json_type

    def make(kind: str, name: str) -> Any:
        return by_json_type(kind + "Definition").definition_class(name=name)

    root = make("ActionSequence", "bench.json")
    for group in range(max(1, nodes // 11)):
        parent = make("ActionSequence", f"group {group}")
        parent.children = [
            make("WaitAction" if index % 2 else "NeckAction", f"leaf {group}.{index}")
            for index in range(10)
        ]
        root.children.append(parent)
    return root


def percentile(values: list[float], fraction: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(fraction * len(ordered)))]


def run_empty(layout: Path) -> dict[str, float]:
    import dearpygui.dearpygui as dpg
    from operator_ui.app import dock_background
    from operator_ui.app.layout_files import DEFAULT_LAYOUT
    from operator_ui.app.operator_app import VIEWPORT_SIZE

    shutil.copyfile(DEFAULT_LAYOUT, layout)  # Dear PyGui writes its init file back on exit
    dpg.create_context()
    dpg.configure_app(
        manual_callback_management=True,
        docking=True,
        docking_space=True,
        init_file=str(layout),
    )
    dpg.create_viewport(title="empty", width=VIEWPORT_SIZE[0], height=VIEWPORT_SIZE[1], vsync=False)
    dpg.setup_dearpygui()
    dpg.show_viewport()
    dock_background.install()  # as the app's viewport is
    times = []
    for frame in range(WARMUP_FRAMES + FRAMES):
        start = time.perf_counter()
        dpg.render_dearpygui_frame()
        dpg.run_callbacks(dpg.get_callback_queue())
        if frame >= WARMUP_FRAMES:
            times.append(time.perf_counter() - start)
    dpg.destroy_context()
    return {"median_ms": 1e3 * statistics.median(times), "p99_ms": 1e3 * percentile(times, 0.99)}


def mirrored_app(nodes: int, layout: Path) -> tuple[Any, Callable[[], None], Any]:
    """An app mirroring a robot replica of about ``nodes`` nodes, synced and warmed up.

    Returns the app, the step (the robot moves a little and changes one leaf's status, the
    robot ticks, the app steps) and the robot's replica.
    """
    import lcm
    from operator_ui.app.layout_files import LayoutFiles
    from operator_ui.app.operator_app import OperatorApp

    from behaviors.fields.replica_role import ReplicaRole
    from behaviors.io.behavior_library import BehaviorLibrary
    from behaviors.sync.replica_link import ReplicaLink
    from behaviors.sync.scene_replica import SceneReplica
    from behaviors.sync.sync_tick import SyncTick
    from behaviors.sync.tree_replica import TreeReplica
    from lcmtypes import channels, robot_state_estimate_t

    lc = lcm.LCM("memq://")
    robot = TreeReplica(ReplicaRole.ROBOT)
    scene = SceneReplica(robot)
    robot.replace_root(tree_of(nodes))
    link = ReplicaLink(lc, robot, time.monotonic, scene)
    robot_tick = SyncTick(robot, link.publish, scene, link.publish_scene)
    app = OperatorApp(lc, BehaviorLibrary(), LayoutFiles(layout))
    app.build()
    assert robot.tree is not None
    leaves = robot.tree.leaves()
    app.ui.view.selected_id = leaves[0].id
    frame = 0

    def step() -> None:
        nonlocal frame
        state = robot_state_estimate_t()  # the robot moves a little every frame: the twin redraws
        state.utime = frame
        state.pelvis_pose.position.x, state.pelvis_pose.position.z = 0.001 * frame, 0.9
        state.pelvis_pose.orientation.w = 1.0
        lc.publish(channels.ROBOT_STATE, state.encode())
        current, following = leaves[frame % len(leaves)], leaves[(frame + 1) % len(leaves)]
        current.is_executing = False
        following.is_executing = True
        following.elapsed_execution_time = 0.1 * frame
        robot_tick.tick(time.monotonic(), time.monotonic())
        app.step()
        frame += 1

    deadline = time.monotonic() + 60
    while not app.client.synced() and time.monotonic() < deadline:
        step()
    if not app.client.synced():
        raise RuntimeError(f"the app did not mirror the {nodes}-node tree within 60 s")
    for _ in range(WARMUP_FRAMES):
        step()
    return app, step, robot


def run_tree(nodes: int, layout: Path) -> dict[str, float]:
    app, step, robot = mirrored_app(nodes, layout)
    app.frame_times_s.clear()
    twin_start, start_s = app.twin.frames_rendered, time.monotonic()
    for _ in range(FRAMES):
        step()
    twin_hz = (app.twin.frames_rendered - twin_start) / (time.monotonic() - start_s)
    times = list(app.frame_times_s)
    shown = len(app.state()["BehaviorTreePanel"]["rows"])
    app.teardown()
    return {
        "nodes": len(robot.tree),
        "rows_shown": shown,
        "median_ms": 1e3 * statistics.median(times),
        "p99_ms": 1e3 * percentile(times, 0.99),
        "twin_hz": twin_hz,
        "twin_render_ms": 1e3 * app.twin.render_time_s,
    }


def run_panels(layout: Path) -> dict[str, float]:
    """The UI thread's CPU time a frame at 500 nodes, with all panels, each big one hidden in
    turn, and none; run with ``LP_NUM_THREADS=0`` so that llvmpipe rasterizes on that thread
    too. CPU time, unlike the clock, does not grow with what else the machine runs."""
    import dearpygui.dearpygui as dpg
    from operator_ui.app import window_tags

    app, step, _robot = mirrored_app(500, layout)

    def cpu_ms() -> float:
        for _ in range(5):  # the change settles (a window shown again lays out)
            step()
        times = []
        for _ in range(PANEL_FRAMES):
            start = time.thread_time()
            step()
            times.append(time.thread_time() - start)
        return 1e3 * statistics.median(times)

    windows = [getattr(window_tags, name) for name in WINDOW_NAMES]
    result = {"all": cpu_ms()}
    for name in PANEL_CASES:
        tag = getattr(window_tags, name)
        dpg.configure_item(tag, show=False)
        result[name] = result["all"] - cpu_ms()
        dpg.configure_item(tag, show=True)
    for tag in windows:
        dpg.configure_item(tag, show=False)
    result["no_panel"] = cpu_ms()
    app.teardown()
    return result


def child(case: str) -> dict[str, float]:
    with tempfile.TemporaryDirectory() as folder:
        layout = Path(folder) / "layout.ini"
        if case == "panels":
            return run_panels(layout)
        return run_empty(layout) if case == "empty" else run_tree(int(case), layout)


def run_case(case: str, env: dict[str, str]) -> dict[str, float]:
    result = subprocess.run(
        [sys.executable, __file__, "--child", case],
        capture_output=True,
        text=True,
        env=env,
        timeout=600,
    )
    if result.returncode != 0:
        raise RuntimeError(f"case {case} failed:\n{result.stdout}{result.stderr}")
    return json.loads(result.stdout.strip().splitlines()[-1])


def with_display() -> tuple[dict[str, str], subprocess.Popen[bytes] | None]:
    env = dict(os.environ)
    if env.get("DISPLAY"):
        return env, None
    if shutil.which("Xvfb") is None:
        raise SystemExit("bench operator: no DISPLAY and no Xvfb (apt-get install xvfb)")
    read, write = os.pipe()
    server = subprocess.Popen(
        ["Xvfb", "-displayfd", str(write), "-screen", "0", "1600x900x24", "-nolisten", "tcp"],
        pass_fds=(write,),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    os.close(write)
    with os.fdopen(read) as stream:
        env["DISPLAY"] = ":" + stream.readline().strip()
    return env, server


def main() -> int:
    parser = argparse.ArgumentParser(prog="bench operator", description=__doc__.split("\n")[0])
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument(
        "--panels",
        action="store_true",
        help="also price each big panel in UI-thread CPU a frame at 500 nodes (LP_NUM_THREADS=0)",
    )
    parser.add_argument("--child", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        print(json.dumps(child(args.child)))
        return 0
    env, server = with_display()
    try:
        empty = run_case("empty", env)
        results = {str(size): run_case(str(size), env) for size in SIZES}
        panels = run_case("panels", {**env, "LP_NUM_THREADS": "0"}) if args.panels else None
    finally:
        if server is not None:
            server.terminate()
            server.wait()
    if args.json:
        targets = {"median_ms_at_500": TARGET_MS, "twin_hz": TWIN_TARGET_HZ}
        print(json.dumps({"empty": empty, "trees": results, "panels": panels, "targets": targets}))
        return 0
    print(f"empty viewport: median {empty['median_ms']:.1f} ms, p99 {empty['p99_ms']:.1f} ms")
    for size, result in results.items():
        print(
            f"{result['nodes']:5d} nodes ({result['rows_shown']} rows): median "
            f"{result['median_ms']:.1f} ms ({result['median_ms'] / empty['median_ms']:.2f}x "
            f"empty), p99 {result['p99_ms']:.1f} ms; twin {result['twin_hz']:.1f} Hz "
            f"({result['twin_render_ms']:.0f} ms a frame)"
        )
    print(f"targets: <= {TARGET_MS:g} ms median at 500 nodes, twin >= {TWIN_TARGET_HZ:g} Hz")
    if panels is not None:
        base = panels["no_panel"]
        priced = ", ".join(
            f"{name.lower().replace('_', ' ')} {panels[name]:.1f} ms" for name in PANEL_CASES
        )
        print(
            f"app-thread CPU a frame at 500 nodes, llvmpipe on that thread: all panels "
            f"{panels['all']:.1f} ms ({panels['all'] / base:.2f}x the docked viewport with no "
            f"panel, {base:.1f} ms); each panel's share: {priced}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
