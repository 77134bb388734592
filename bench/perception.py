"""Perception timings: detector latency, the point-cloud step, and the latch-post capsule sweep.

Detectors run on a 320 x 240 door render (the learned one only when its weights are present).
The point-cloud step is back-projection to world plus open3d's voxel downsampling. The sweep
is the door frame's: 97 yaw samples (pi/96 steps over +-90 deg) of a vertical capsule about a
hinge, over the ~375k points of a 960 x 720 depth render: the interval-counting sweep in torch
(CUDA when present) and in numpy, beside the crop-and-broadcast counter of a few capsules and
the plain numpy loop over capsules, all in this run.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import time
from collections.abc import Callable

import numpy as np

from robot.perception.depth_point_cloud import camera_in_world, depth_array, points_in_world
from robot.perception.detector import DetectorInput
from robot.perception.detector_registry import LEARNED_MODEL_NAME, make_detector
from robot.perception.perception_errors import DetectorError
from robot.perception.perception_pipeline import PerceptionPipeline
from robot.perception.sim_segmentation_detector import SimSegmentationDetector
from robot.perception.voxel_filter import voxel_downsample
from robot.scene.capsule_counter import (
    count_in_vertical_capsules,
    count_in_vertical_capsules_loop,
    torch_device,
)
from robot.scene.yaw_capsule_sweep import count_in_yaw_swept_capsules
from robot.sim.camera_renderer import CameraRenderer
from robot.sim.simulation import Simulation

# the calling thread's CPU time of each timed step, by the same key as its wall time [ms]
CPU_MS: dict[str, float] = {}


def median_ms(function: Callable[[], object], repeats: int, key: str = "") -> float:
    """The median wall time of ``function`` [ms]; with a key, its median CPU time in CPU_MS."""
    function()
    times, cpu = [], []
    for _ in range(repeats):
        start, start_cpu = time.perf_counter(), time.thread_time()
        function()
        times.append(time.perf_counter() - start)
        cpu.append(time.thread_time() - start_cpu)
    if key:
        CPU_MS[key] = statistics.median(cpu) * 1e3
    return statistics.median(times) * 1e3


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--repeats", type=int, default=30)
    args = parser.parse_args()
    sim = Simulation("door", 1)
    renderer = CameraRenderer(sim.model)
    frame = renderer.render(sim.data)
    color, depth = renderer.messages(frame, 0)
    segmentation = renderer.segmentation_message(frame, 0)
    renderer.close()
    camera = camera_in_world(depth)
    depth_m = depth_array(depth)
    inputs = DetectorInput(frame.color, depth_m, frame.segmentation, segmentation.class_names)
    results: dict[str, float] = {}
    sim_detector = SimSegmentationDetector()
    results["sim_segmentation_detect_ms"] = median_ms(
        lambda: sim_detector.detect(inputs), args.repeats, "sim_segmentation_detect_ms"
    )
    try:
        learned = make_detector(LEARNED_MODEL_NAME)
        results["learned_detect_ms"] = median_ms(
            lambda: learned.detect(inputs), args.repeats, "learned_detect_ms"
        )
    except DetectorError as error:
        print(f"learned detector skipped: {error}")
    pipeline = PerceptionPipeline(sim_detector)
    results["pipeline_sim_segmentation_ms"] = median_ms(
        lambda: pipeline.process(color, depth, segmentation, camera), args.repeats
    )
    results["back_projection_ms"] = median_ms(lambda: points_in_world(depth), args.repeats)
    cloud = points_in_world(depth)
    results["voxel_downsample_1cm_ms"] = median_ms(
        lambda: voxel_downsample(cloud, 0.01), args.repeats
    )

    big = CameraRenderer(sim.model, width_px=960, height_px=720)
    _, big_depth = big.messages(big.render(sim.data), 0)
    big.close()
    points = points_in_world(big_depth)
    hinge = np.array([1.5, 0.445])
    first, step, samples = -math.pi, math.pi / 96, 97
    yaws = first + step * np.arange(samples)
    centers = hinge + 0.945 * np.stack([np.cos(yaws), np.sin(yaws)], 1)
    band = (0.7, 1.3, 0.07)
    results["sweep_points"] = float(len(points))
    results["sweep_capsules"] = float(samples)
    for backend in ("torch", "numpy"):
        results[f"sweep_{backend}_ms"] = median_ms(
            lambda b=backend: count_in_yaw_swept_capsules(
                points, hinge, 0.945, first, step, samples, *band, backend=b
            ),
            args.repeats,
            f"sweep_{backend}_ms",
        )
    results["sweep_numpy_broadcast_ms"] = median_ms(
        lambda: count_in_vertical_capsules(points, centers, *band, backend="numpy"),
        max(3, args.repeats // 3),
        "sweep_numpy_broadcast_ms",
    )
    results["sweep_numpy_loop_ms"] = median_ms(
        lambda: count_in_vertical_capsules_loop(points, centers, *band),
        max(3, args.repeats // 10),
        "sweep_numpy_loop_ms",
    )
    if args.json:
        cpu = {f"{key.removesuffix('_ms')}_cpu_ms": value for key, value in CPU_MS.items()}
        print(json.dumps({**results, **cpu, "torch_device": torch_device()}))
        return
    print(
        f"detectors and point cloud on a 320x240 door render (median of {args.repeats}; wall "
        "time, and for the detectors this thread's CPU time; the learned one runs on 1 thread):"
    )
    for key in (
        "sim_segmentation_detect_ms",
        "learned_detect_ms",
        "pipeline_sim_segmentation_ms",
        "back_projection_ms",
        "voxel_downsample_1cm_ms",
    ):
        if key in results:
            cpu = f"   CPU {CPU_MS[key]:8.2f} ms" if key in CPU_MS else ""
            print(f"  {key:32} {results[key]:8.2f} ms{cpu}")
    loop = results["sweep_numpy_loop_ms"]
    print(
        f"latch-post sweep: {int(results['sweep_capsules'])} capsules over "
        f"{int(results['sweep_points'])} points (torch on {torch_device()}); wall time, and "
        "this thread's CPU time (what the step costs on a machine others share):"
    )
    sweeps = ("sweep_torch_ms", "sweep_numpy_ms", "sweep_numpy_broadcast_ms", "sweep_numpy_loop_ms")
    for key in sweeps:
        print(
            f"  {key:32} {results[key]:8.2f} ms   x{loop / results[key]:6.1f} vs the loop   "
            f"CPU {CPU_MS[key]:8.2f} ms   x{CPU_MS['sweep_numpy_loop_ms'] / CPU_MS[key]:6.1f}"
        )


if __name__ == "__main__":
    main()
