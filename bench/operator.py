"""Operator app frame time for trees of 50, 500 and 2000 nodes with live sync, against an empty
viewport measured in the same run.

Each case runs in its own process (a fresh Dear PyGui context and twin thread) under the
display in DISPLAY, or a private Xvfb started for the run. The app runs every panel; a robot
replica in the same process on memq:// executes its leaves one after another (each tick one
leaf's status changes), so every frame merges live status. The frame time is the app's whole
local work: draw every panel, render, run callbacks. A ROBOT_STATE that moves every frame keeps
the 3D twin's render thread busy; its rate is the frames it finished per second of the run.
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
from pathlib import Path
from typing import Any

SIZES = (50, 500, 2000)
FRAMES = 90
WARMUP_FRAMES = 10
TARGET_MS = 16.0
TWIN_TARGET_HZ = 10.0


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
    times = []
    for frame in range(WARMUP_FRAMES + FRAMES):
        start = time.perf_counter()
        dpg.render_dearpygui_frame()
        dpg.run_callbacks(dpg.get_callback_queue())
        if frame >= WARMUP_FRAMES:
            times.append(time.perf_counter() - start)
    dpg.destroy_context()
    return {"median_ms": 1e3 * statistics.median(times), "p99_ms": 1e3 * percentile(times, 0.99)}


def run_tree(nodes: int, layout: Path) -> dict[str, float]:
    import lcm
    from operator_ui.app.layout_files import LayoutFiles
    from operator_ui.app.operator_app import OperatorApp

    from behaviors.fields.replica_role import ReplicaRole
    from behaviors.io.behavior_library import BehaviorLibrary
    from behaviors.sync.replica_link import ReplicaLink
    from behaviors.sync.scene_replica import SceneReplica
    from behaviors.sync.tree_replica import TreeReplica

    lc = lcm.LCM("memq://")
    robot = TreeReplica(ReplicaRole.ROBOT)
    scene = SceneReplica(robot)
    robot.replace_root(tree_of(nodes))
    link = ReplicaLink(lc, robot, time.monotonic, scene)
    from behaviors.sync.sync_tick import SyncTick

    robot_tick = SyncTick(robot, link.publish, scene, link.publish_scene)
    app = OperatorApp(lc, BehaviorLibrary(), LayoutFiles(layout))
    app.build()
    assert robot.tree is not None
    leaves = robot.tree.leaves()
    app.ui.view.selected_id = leaves[0].id

    from lcmtypes import channels, robot_state_estimate_t

    def robot_step(frame: int) -> None:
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

    deadline = time.monotonic() + 60
    frame = 0
    while not app.client.synced() and time.monotonic() < deadline:
        robot_step(frame)
        app.step()
        frame += 1
    if not app.client.synced():
        raise RuntimeError(f"the app did not mirror the {nodes}-node tree within 60 s")
    for _ in range(WARMUP_FRAMES):
        robot_step(frame)
        app.step()
        frame += 1
    app.frame_times_s.clear()
    twin_start, start_s = app.twin.frames_rendered, time.monotonic()
    for _ in range(FRAMES):
        robot_step(frame)
        app.step()
        frame += 1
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


def child(case: str) -> dict[str, float]:
    with tempfile.TemporaryDirectory() as folder:
        layout = Path(folder) / "layout.ini"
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
    parser.add_argument("--child", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        print(json.dumps(child(args.child)))
        return 0
    env, server = with_display()
    try:
        empty = run_case("empty", env)
        results = {str(size): run_case(str(size), env) for size in SIZES}
    finally:
        if server is not None:
            server.terminate()
            server.wait()
    if args.json:
        targets = {"median_ms_at_500": TARGET_MS, "twin_hz": TWIN_TARGET_HZ}
        print(json.dumps({"empty": empty, "trees": results, "targets": targets}))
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
    return 0


if __name__ == "__main__":
    sys.exit(main())
