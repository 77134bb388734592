"""``bin/perception``: head camera images and the estimated state in, detections and cloud out."""

from __future__ import annotations

import argparse
import collections
import logging
import signal
import sys
import time
from collections.abc import Callable
from typing import Any

from behaviors.errors import StackError
from lcmtypes import channels
from lcmtypes.connection import LcmUnavailableError, lcm_url, open_lcm
from lcmtypes.guarded_edge import GuardedEdge
from lcmtypes.heartbeat_publisher import HeartbeatPublisher
from robot.model.robot_description import load_robot_description
from robot.model.robot_frames import RobotFrames, from_state_message
from robot.perception.depth_point_cloud import optical_in_world
from robot.perception.detector_registry import make_detector
from robot.perception.perception_config import PerceptionConfig
from robot.perception.perception_pipeline import PerceptionPipeline
from robot.perception.sim_segmentation_detector import SIM_SEGMENTATION, SegmentationNoise
from robot.process.edge_loop import EdgeLoop

LOG = logging.getLogger(__name__)

PROCESS_NAME = "perception"
# robot states kept to find the one of a capture's utime (0.4 s at 500 Hz)
STATE_HISTORY = 200
# captures waiting for their parts or their state; older ones are dropped, counted
PENDING_CAPTURES = 4
CAPTURE = "capture"
"""What drops of a whole capture (color, depth and segmentation of one utime) count under."""


class PerceptionProcess(EdgeLoop):
    """Owns the LCM handle of a ``PerceptionPipeline``.

    A capture is processed once its CAMERA_COLOR and CAMERA_DEPTH (and, for the
    ``sim_segmentation`` backend, CAMERA_SEGMENTATION) of one utime and the ROBOT_STATE of that
    utime have arrived; the camera pose is the estimated ``Camera`` frame of that state. Every
    capture gives a DETECTIONS message; every ``point_cloud_period``-th a POINT_CLOUD.
    PERCEPTION_CONFIG changes the model and what is reported at run time. Every bad input (an
    undecodable message, a malformed image, an unknown model name) is logged, counted by
    channel and reason on the process's guarded edge (``edge.rejections``, reported by the
    heartbeat), and changes nothing else: perception keeps running with what it had.

    Args:
        lc: the LCM handle (or the process's guarded edge).
        config: the starting configuration.
        noise: the noise of the ``sim_segmentation`` backend.
        seed: seeds the detectors' randomness.
        monotonic: the wall clock of the heartbeat [s].
    """

    handle_timeout_ms = 50

    def __init__(
        self,
        lc: Any,
        config: PerceptionConfig = PerceptionConfig(),
        noise: SegmentationNoise = SegmentationNoise(),
        seed: int = 0,
        monotonic: Callable[[], float] = time.monotonic,
    ) -> None:
        self.edge = GuardedEdge.of(lc)
        self.noise = noise
        self.seed = seed
        self._monotonic = monotonic
        self.pipeline = PerceptionPipeline(make_detector(config.model_name, noise, seed), config)
        self.frames = RobotFrames(load_robot_description())
        self.heartbeat = HeartbeatPublisher(self.edge, PROCESS_NAME, 10.0)
        self.published_detections = 0
        self.published_clouds = 0
        self.stopped = False
        self._states: collections.deque[Any] = collections.deque(maxlen=STATE_HISTORY)
        self._captures: dict[int, dict[str, Any]] = {}
        self._subscriptions = [
            self.edge.subscribe(channel, self._handler(kind))
            for channel, kind in (
                (channels.CAMERA_COLOR, "color"),
                (channels.CAMERA_DEPTH, "depth"),
                (channels.CAMERA_SEGMENTATION, "segmentation"),
                (channels.ROBOT_STATE, "state"),
                (channels.PERCEPTION_CONFIG, "config"),
            )
        ]

    @property
    def config(self) -> PerceptionConfig:
        """The configuration in force."""
        return self.pipeline.config

    # -- the guarded edge ----------------------------------------------------------------------

    def _reject(self, channel: str, reason: str, detail: str) -> None:
        self.edge.reject(channel, reason, detail)
        self.heartbeat.error(f"{channel} {reason}: {detail}")

    def _handler(self, kind: str) -> Callable[[str, Any], None]:
        def receive(channel: str, message: Any) -> None:
            try:
                self._on_message(kind, message)
            except StackError as error:
                self._reject(channel, "refused", str(error))

        return receive

    # -- inbox ---------------------------------------------------------------------------------

    def _on_message(self, kind: str, message: Any) -> None:
        if kind == "state":
            self._states.append(message)
        elif kind == "config":
            self._configure(message)
            return
        else:
            capture = self._captures.setdefault(int(message.utime), {})
            capture[kind] = message
            while len(self._captures) > PENDING_CAPTURES:
                oldest = min(self._captures)
                del self._captures[oldest]
                self._reject(
                    CAPTURE, "incomplete", f"capture at utime {oldest} never completed"
                )
        self._process_ready()

    def _configure(self, message: Any) -> None:
        config = self.config.updated(message)
        if config.model_name != self.pipeline.detector.model_name:
            # an unknown name raises here and leaves the detector in force
            self.pipeline.detector = make_detector(config.model_name, self.noise, self.seed)
            LOG.info("detector is now %r", config.model_name)
        self.pipeline.config = config

    def _needs_segmentation(self) -> bool:
        return self.pipeline.detector.model_name == SIM_SEGMENTATION

    def _process_ready(self) -> None:
        newest_state = self._states[-1].utime if self._states else None
        for utime in sorted(self._captures):
            capture = self._captures[utime]
            if "color" not in capture or "depth" not in capture:
                continue
            if self._needs_segmentation() and "segmentation" not in capture:
                continue
            if newest_state is None or newest_state < utime:
                continue
            del self._captures[utime]
            self._process(utime, capture)

    def _camera_at(self, utime: int) -> Any:
        state = min(self._states, key=lambda s: abs(int(s.utime) - utime))
        pelvis, joints = from_state_message(state)
        poses = self.frames.poses_in_world(pelvis, self.frames.joint_array(joints))
        return optical_in_world(poses["Camera"])

    def _process(self, utime: int, capture: dict[str, Any]) -> None:
        try:
            output = self.pipeline.process(
                capture["color"],
                capture["depth"],
                capture.get("segmentation"),
                self._camera_at(utime),
            )
        except StackError as error:
            self._reject(CAPTURE, "refused", f"capture at utime {utime}: {error}")
            return
        self.edge.publish(channels.DETECTIONS, output.detections.encode())
        self.published_detections += 1
        if output.point_cloud is not None:
            self.edge.publish(channels.POINT_CLOUD, output.point_cloud.encode())
            self.published_clouds += 1
        self.heartbeat.iteration(self._monotonic(), utime)

    # -- loop ----------------------------------------------------------------------------------

    def close(self) -> None:
        """Unsubscribes everything."""
        for subscription in self._subscriptions:
            self.edge.unsubscribe(subscription)
        self._subscriptions.clear()


def main(argv: list[str] | None = None) -> int:
    """Run bin/perception."""
    parser = argparse.ArgumentParser(prog=PROCESS_NAME, description=__doc__.split(": ", 1)[1])
    parser.add_argument("--model", default=SIM_SEGMENTATION, help="detector backend")
    parser.add_argument("--min-confidence", type=float, default=0.0, help="[-]")
    parser.add_argument("--voxel-size", type=float, default=0.01, help="point cloud voxel [m]")
    parser.add_argument(
        "--cloud-period", type=int, default=3, help="a POINT_CLOUD every this many images"
    )
    parser.add_argument("--miss", type=float, default=0.0, help="sim_segmentation miss rate")
    parser.add_argument(
        "--confidence", type=float, default=0.95, help="sim_segmentation mean confidence"
    )
    parser.add_argument(
        "--confidence-jitter", type=float, default=0.02, help="sim_segmentation jitter"
    )
    parser.add_argument(
        "--erosion", type=int, default=0, help="sim_segmentation mask erosion (<0 dilates) [px]"
    )
    parser.add_argument(
        "--false-positive", type=float, default=0.0, help="sim_segmentation false positives"
    )
    parser.add_argument("--seed", type=int, default=0, help="seeds the detector noise")
    parser.add_argument("--duration", type=float, help="stop after this many seconds")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format=f"{PROCESS_NAME}: %(message)s")
    try:
        config = PerceptionConfig(
            model_name=args.model,
            min_confidence=args.min_confidence,
            voxel_size_m=args.voxel_size,
            point_cloud_period=args.cloud_period,
        )
        noise = SegmentationNoise(
            args.miss, args.confidence, args.confidence_jitter, args.erosion, args.false_positive
        )
        lc = open_lcm()
        process = PerceptionProcess(lc, config, noise, args.seed)
    except LcmUnavailableError as error:
        print(f"{PROCESS_NAME}: {error}", file=sys.stderr)
        return 1
    except StackError as error:
        print(f"{PROCESS_NAME}: {error}", file=sys.stderr)
        return 2
    signal.signal(signal.SIGTERM, lambda *_: process.stop())
    signal.signal(signal.SIGINT, lambda *_: process.stop())
    print(f"{PROCESS_NAME}: detector {args.model!r} on {lcm_url()}", flush=True)
    process.run(args.duration)
    process.close()
    print(
        f"{PROCESS_NAME}: stopped after {process.published_detections} detection lists, "
        f"{process.published_clouds} clouds; "
        f"rejected: {process.edge.rejections.summary() or 'none'}",
        flush=True,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
