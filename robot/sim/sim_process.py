"""``bin/sim``: the MuJoCo humanoid on LCM, in lockstep with its controller or in real time."""

from __future__ import annotations

import argparse
import json
import logging
import signal
import sys
import time
from collections.abc import Callable
from typing import Any

from behaviors.errors import StackError
from lcmtypes import channels, sim_control_t
from lcmtypes.connection import LcmUnavailableError, lcm_url, open_lcm
from lcmtypes.guarded_edge import GuardedEdge
from lcmtypes.heartbeat_publisher import HeartbeatPublisher
from robot.sim.camera_renderer import CameraRenderer, DepthNoise
from robot.sim.deadline_monitor import DeadlineMonitor, DeadlineReport
from robot.sim.sim_errors import SimulationError
from robot.sim.simulation import Simulation

LOG = logging.getLogger(__name__)

PROCESS_NAME = "sim"
DEFAULT_COMMAND_TIMEOUT_S = 0.1
DEFAULT_CAMERA_RATE_HZ = 10.0
# how long a paused loop sleeps in LCM between looks at the stop flag [s]
PAUSED_POLL_S = 0.05
# a real-time loop further behind the wall clock than this restarts its pacing [s]
MAX_LAG_S = 0.1

RendererFactory = Callable[[Any], CameraRenderer]


class SimProcess:
    """Owns the LCM handle of a Simulation: publishes its sensors, applies commands, steps.

    Each tick k publishes SIM_SENSORS and GROUND_TRUTH stamped with the simulation time, and
    CAMERA_COLOR / CAMERA_DEPTH (and CAMERA_SEGMENTATION, the ground-truth class render, when the
    renderer segments) on the ticks of the camera rate (of simulation time), all with one utime. In
    lockstep (the default) it then waits up to ``command_timeout_s`` of wall time for the
    JOINT_COMMAND whose utime equals that stamp, applies it and steps; without one it counts a
    timeout and steps under the command it holds (zero torque before the first). A command for
    another tick is stale: counted and dropped. With ``realtime`` it never waits: every command is
    applied as it arrives and ``run`` paces the steps to the wall clock, and ``deadlines`` counts
    every tick whose command did not arrive within one period of its sensors. SIM_CONTROL resets,
    pauses, resumes and pushes; while paused nothing is published but the heartbeat.

    Args:
        lc: the LCM handle.
        simulation: the world to step.
        realtime: pace to the wall clock instead of waiting for commands.
        command_timeout_s: lockstep wait for the command of a tick [s of wall time].
        camera_rate_hz: camera captures per second of simulation time; 0 for none.
        renderer_factory: builds the camera renderer for a model (again after each reset);
            None publishes no camera images.
        monotonic: the wall clock, used only for waiting, pacing and the heartbeat [s].
    """

    def __init__(
        self,
        lc: Any,
        simulation: Simulation,
        realtime: bool = False,
        command_timeout_s: float = DEFAULT_COMMAND_TIMEOUT_S,
        camera_rate_hz: float = DEFAULT_CAMERA_RATE_HZ,
        renderer_factory: RendererFactory | None = None,
        monotonic: Callable[[], float] = time.monotonic,
    ) -> None:
        if command_timeout_s < 0.0:
            raise ValueError(f"command timeout must not be negative, got {command_timeout_s} s")
        if camera_rate_hz < 0.0:
            raise ValueError(f"camera rate must not be negative, got {camera_rate_hz} Hz")
        self.edge = GuardedEdge.of(lc)
        self.sim = simulation
        self.realtime = realtime
        self.command_timeout_s = command_timeout_s
        self.camera_rate_hz = camera_rate_hz
        self._renderer_factory = renderer_factory
        self._monotonic = monotonic
        self.heartbeat = HeartbeatPublisher(self.edge, PROCESS_NAME, 1.0 / simulation.timestep_s)
        self.renderer: CameraRenderer | None = None
        self._make_renderer()
        self.ticks = 0
        self.command_timeouts = 0
        self.commands_applied = 0
        self.commands_rejected = 0
        self.stale_commands = 0
        self.control_errors = 0
        self.camera_frames = 0
        self.stopped = False
        self._awaited_utime: int | None = None
        self._answered = False
        self._resets = 0
        self.deadlines = DeadlineMonitor(simulation.timestep_s)
        self.edge.subscribe(channels.JOINT_COMMAND, self._on_command)
        self.edge.subscribe(channels.SIM_CONTROL, self._on_control)

    def _make_renderer(self) -> None:
        if self.renderer is not None:
            self.renderer.close()
            self.renderer = None
        if self._renderer_factory is not None and self.camera_rate_hz > 0.0:
            self.renderer = self._renderer_factory(self.sim.model)

    @property
    def camera_period_ticks(self) -> int:
        """Ticks between camera captures; 0 when there are none."""
        if self.renderer is None or self.camera_rate_hz <= 0.0:
            return 0
        return max(1, round(1.0 / (self.camera_rate_hz * self.sim.timestep_s)))

    # -- inbox ---------------------------------------------------------------------------------

    @property
    def decode_errors(self) -> int:
        """Messages the guarded edge dropped before they reached the simulation."""
        return self.edge.rejections.total - self.stale_commands

    def _on_command(self, channel: str, command: Any) -> None:
        if self.realtime:
            self.deadlines.answered(command.utime, self._monotonic())
        else:
            if command.utime != self._awaited_utime or self._answered:
                self.stale_commands += 1
                self.edge.reject(
                    channel,
                    "stale",
                    f"joint command for utime {command.utime} while at {self._awaited_utime}",
                )
                return
            # a refused command still answers the tick: waiting longer would not fix it
            self._answered = True
        try:
            self.sim.apply(command)
        except StackError as error:
            self.commands_rejected += 1
            LOG.warning("refused a joint command (%d so far): %s", self.commands_rejected, error)
            self.heartbeat.error(f"refused joint command: {error}")
            return
        self.commands_applied += 1

    def _on_control(self, channel: str, control: Any) -> None:
        try:
            if control.command == sim_control_t.RESET:
                self.sim.reset(world=control.world_name or None, seed=int(control.random_seed))
                self._resets += 1
                self._make_renderer()
                LOG.info("reset to world %r seed %d", self.sim.world, self.sim.seed)
            elif control.command == sim_control_t.PAUSE:
                self.sim.pause()
            elif control.command == sim_control_t.RESUME:
                self.sim.resume()
            elif control.command == sim_control_t.PUSH:
                force, point = control.force, control.point
                self.sim.push(
                    control.body_name,
                    (force.x, force.y, force.z),
                    control.duration_s,
                    (point.x, point.y, point.z),
                )
            else:
                raise SimulationError(f"unknown sim_control_t command {control.command}")
        except StackError as error:
            self.control_errors += 1
            LOG.warning("refused a %s request: %s", channel, error)
            self.heartbeat.error(f"refused {channel} request: {error}")

    def handle_pending(self) -> int:
        """Handles every message already received, without waiting; returns how many."""
        handled = 0
        while self._handle(0) > 0:
            handled += 1
        return handled

    def _handle(self, timeout_ms: int) -> int:
        try:
            return int(self.edge.handle_timeout(timeout_ms))
        except OSError:
            # a signal interrupts LCM's select; SIGTERM/SIGINT set ``stopped`` first
            return 0

    # -- ticking -------------------------------------------------------------------------------

    def publish_outputs(self) -> int:
        """Publishes the sensors, ground truth and (when due) camera images of this tick.

        Returns:
            The utime they carry [us].
        """
        sim = self.sim
        utime = sim.utime
        self.edge.publish(channels.SIM_SENSORS, sim.sensors_message(utime).encode())
        if self.realtime:
            self.deadlines.published(utime, self._monotonic())
        self.edge.publish(channels.GROUND_TRUTH, sim.ground_truth_message(utime).encode())
        period = self.camera_period_ticks
        if self.renderer is not None and period and sim.tick % period == 0:
            frame = self.renderer.render(sim.data)
            color, depth = self.renderer.messages(frame, utime)
            self.edge.publish(channels.CAMERA_COLOR, color.encode())
            self.edge.publish(channels.CAMERA_DEPTH, depth.encode())
            if frame.segmentation is not None:
                segmentation = self.renderer.segmentation_message(frame, utime)
                self.edge.publish(channels.CAMERA_SEGMENTATION, segmentation.encode())
            self.camera_frames += 1
        return utime

    def tick(self) -> bool:
        """One control tick: publish, get the command (lockstep: wait for it), step.

        Returns:
            Whether the simulation stepped (not while paused, nor when reset mid-tick).
        """
        if self.sim.paused:
            self._handle(int(PAUSED_POLL_S * 1000))
            if self.sim.paused:
                self.heartbeat.iteration(self._monotonic(), self.sim.utime)
                return False
        resets = self._resets
        self.handle_pending()
        if self.sim.paused or resets != self._resets:
            return False
        utime = self.publish_outputs()
        if self.realtime:
            self.handle_pending()
        else:
            self._await_command(utime)
        if self.sim.paused or resets != self._resets:
            return False
        self.sim.step()
        self.ticks += 1
        self.heartbeat.iteration(self._monotonic(), self.sim.utime)
        return True

    def _await_command(self, utime: int) -> None:
        self._awaited_utime, self._answered = utime, False
        deadline_s = self._monotonic() + self.command_timeout_s
        while not self._answered and not self.stopped:
            remaining_s = deadline_s - self._monotonic()
            if remaining_s <= 0.0:
                # a last look: the answer may already be queued
                self.handle_pending()
                break
            self._handle(max(1, int(remaining_s * 1000)))
        if not self._answered and not self.stopped:
            self.command_timeouts += 1
            LOG.debug("no joint command for utime %d (%d timeouts)", utime, self.command_timeouts)
            self.heartbeat.error(f"no joint command for utime {utime} ({self.command_timeouts})")
        self._awaited_utime = None

    def run_ticks(self, count: int) -> int:
        """Runs ``count`` ticks as fast as commands allow, without pacing; returns steps taken."""
        return sum(self.tick() for _ in range(count))

    def stop(self) -> None:
        """Ends ``run`` after the current tick (safe from a signal handler)."""
        self.stopped = True

    def run(self, duration_s: float | None = None) -> None:
        """Ticks until ``stop``: lockstep as fast as the controller answers, or paced in real time.

        Args:
            duration_s: stop once the simulation time reaches this [s]; None runs until ``stop``.
        """
        period_s = self.sim.timestep_s
        deadline_s = self._monotonic() + period_s
        while not self.stopped and (duration_s is None or self.sim.time_s < duration_s - 1e-9):
            stepped = self.tick()
            if not (self.realtime and stepped):
                continue
            remaining_s = deadline_s - self._monotonic()
            while remaining_s > 0.0 and not self.stopped:
                self._handle(max(1, int(remaining_s * 1000)))
                remaining_s = deadline_s - self._monotonic()
            deadline_s += period_s
            if self._monotonic() - deadline_s > MAX_LAG_S:
                deadline_s = self._monotonic() + period_s
        self.deadlines.resolve_all(self._monotonic())

    def close(self) -> None:
        """Frees the renderer."""
        if self.renderer is not None:
            self.renderer.close()
            self.renderer = None


def deadline_summary(report: DeadlineReport) -> dict[str, float]:
    """The miss count and rate and the latency distribution [ms] of a real-time run."""
    summary: dict[str, float] = {
        "ticks": report.ticks,
        "misses": report.misses,
        "miss_rate": report.miss_rate,
        "answered": len(report.latencies_s),
    }
    for label, fraction in (("p50", 0.5), ("p90", 0.9), ("p99", 0.99), ("p999", 0.999)):
        summary[f"latency_{label}_ms"] = 1e3 * report.percentile_s(fraction)
    summary["latency_max_ms"] = 1e3 * max(report.latencies_s, default=float("nan"))
    return summary


def _parse_params(pairs: list[str]) -> dict[str, Any]:
    # values stay text: the world builders parse them
    params: dict[str, Any] = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or not key:
            raise argparse.ArgumentTypeError(f"--param {pair!r}: expected KEY=VALUE")
        params[key] = value
    return params


def main(argv: list[str] | None = None) -> int:
    """Run bin/sim."""
    parser = argparse.ArgumentParser(prog=PROCESS_NAME, description=__doc__.split(": ", 1)[1])
    parser.add_argument("--world", default="flat", help="flat, door or table")
    parser.add_argument("--seed", type=int, default=0, help="seed of the world's random draws")
    parser.add_argument("--param", action="append", default=[], help="world parameter KEY=VALUE")
    parser.add_argument("--timestep", type=float, default=0.002, help="physics step [s]")
    parser.add_argument("--realtime", action="store_true", help="pace to the wall clock")
    parser.add_argument(
        "--command-timeout",
        type=float,
        default=DEFAULT_COMMAND_TIMEOUT_S,
        help="lockstep wait for a tick's joint command [s]",
    )
    parser.add_argument(
        "--camera-rate", type=float, default=DEFAULT_CAMERA_RATE_HZ, help="[Hz of sim time]; 0 off"
    )
    parser.add_argument("--camera-width", type=int, default=320, help="[px]")
    parser.add_argument("--camera-height", type=int, default=240, help="[px]")
    parser.add_argument("--depth-sigma-base", type=float, default=0.001, help="[m]")
    parser.add_argument("--depth-sigma-quadratic", type=float, default=0.002, help="[1/m]")
    parser.add_argument("--depth-dropout", type=float, default=0.01, help="probability [-]")
    parser.add_argument(
        "--no-segmentation",
        action="store_true",
        help="do not render or publish the ground-truth segmentation",
    )
    parser.add_argument("--duration", type=float, help="stop at this simulation time [s]")
    parser.add_argument(
        "--deadline-report",
        type=str,
        metavar="FILE",
        help="with --realtime: write the missed deadlines and latencies as JSON at exit",
    )
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format=f"{PROCESS_NAME}: %(message)s")
    try:
        params = _parse_params(args.param)
        simulation = Simulation(args.world, args.seed, args.timestep, **params)
        noise = DepthNoise(args.depth_sigma_base, args.depth_sigma_quadratic, args.depth_dropout)
    except (argparse.ArgumentTypeError, ValueError) as error:
        print(f"{PROCESS_NAME}: {error}", file=sys.stderr)
        return 2
    try:
        lc = open_lcm()
    except LcmUnavailableError as error:
        print(f"{PROCESS_NAME}: {error}", file=sys.stderr)
        return 1

    def renderer_factory(model: Any) -> CameraRenderer:
        return CameraRenderer(
            model,
            width_px=args.camera_width,
            height_px=args.camera_height,
            noise=noise,
            seed=args.seed,
            segmentation=not args.no_segmentation,
        )

    try:
        process = SimProcess(
            lc,
            simulation,
            realtime=args.realtime,
            command_timeout_s=args.command_timeout,
            camera_rate_hz=args.camera_rate,
            renderer_factory=renderer_factory if args.camera_rate > 0.0 else None,
        )
    except Exception as error:  # noqa: BLE001 - GL back ends fail in many ways
        print(
            f"{PROCESS_NAME}: cannot render the cameras ({error}); set MUJOCO_GL=egl or osmesa, "
            "or pass --camera-rate 0",
            file=sys.stderr,
        )
        return 1
    signal.signal(signal.SIGTERM, lambda *_: process.stop())
    signal.signal(signal.SIGINT, lambda *_: process.stop())
    mode = "real time" if args.realtime else f"lockstep (timeout {args.command_timeout:g} s)"
    print(
        f"{PROCESS_NAME}: world {args.world!r} seed {args.seed} in {mode}, dt "
        f"{args.timestep:g} s, cameras {args.camera_rate:g} Hz on {lcm_url()}",
        flush=True,
    )
    try:
        process.run(args.duration)
    finally:
        process.close()
    print(
        f"{PROCESS_NAME}: stopped at t={simulation.time_s:.3f} s after {process.ticks} ticks, "
        f"{process.command_timeouts} command timeouts, {process.commands_rejected} refused, "
        f"{process.stale_commands} stale",
        flush=True,
    )
    if args.realtime:
        summary = deadline_summary(process.deadlines.report())
        print(
            f"{PROCESS_NAME}: {summary['misses']} of {summary['ticks']} ticks missed the "
            f"{1e3 * simulation.timestep_s:g} ms deadline; latency p50 "
            f"{summary['latency_p50_ms']:.3f} ms, p99 {summary['latency_p99_ms']:.3f} ms",
            flush=True,
        )
        if args.deadline_report:
            with open(args.deadline_report, "w", encoding="utf-8") as file:
                json.dump(summary, file)
    return 0


if __name__ == "__main__":
    sys.exit(main())
