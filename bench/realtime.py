"""Real time: the paced sim, estimator, controller, perception and a walking behavior.

``bin/sim --realtime`` paces the physics to the wall clock and never waits, like hardware, and
renders the head camera at 10 Hz for perception; the estimator, the controller, perception and
``bin/behavior`` (walking ``walk/WalkSquare.json`` under its own automatic execution) run beside
it as separate processes on loopback multicast inside a private network namespace. The sim
counts every tick whose joint command did not come within the 2 ms period of its sensors
(sensors published to command received, through estimator and controller). Printed: the miss
rate, that latency's distribution and each process's share of one CPU over the run.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from figures import Figure, print_table
from private_run import result_in_private_network

from robot.process.private_network import in_private_network

REPO = Path(__file__).resolve().parents[1]
URL = "udpm://239.255.76.67:7667?ttl=0"
DEFAULT_DURATION_S = 60.0
CHILDREN = (
    ("estimator", ["robot.estimation.estimator_process"]),
    ("controller", ["robot.control.wholebody.controller_process"]),
    ("perception", ["robot.perception.perception_process"]),
    ("behavior", ["robot.behavior.behavior_command", "walk/WalkSquare.json"]),
)


def _cpu_s(pid: int) -> float:
    # utime + stime of /proc/PID/stat, fields 14 and 15, in clock ticks
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def measure(duration_s: float) -> dict[str, object]:
    """Runs the stack for ``duration_s`` of wall time; the sim's report and CPU shares."""
    env = {**os.environ, "LCM_DEFAULT_URL": URL, "PYTHONUNBUFFERED": "1"}
    env.setdefault("MUJOCO_GL", "egl")
    with tempfile.TemporaryDirectory(prefix="bench-realtime-") as folder:
        logs = Path(folder)
        report_path = logs / "deadlines.json"
        children: dict[str, subprocess.Popen[bytes]] = {}

        def start(name: str, args: list[str]) -> None:
            with (logs / f"{name}.log").open("wb") as log:
                children[name] = subprocess.Popen(
                    [sys.executable, "-m", *args], cwd=REPO, env=env,
                    stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT,
                )

        try:
            for name, args in CHILDREN:
                start(name, args)
            for name in ("estimator", "controller"):
                # each prints its channels once it is subscribed
                deadline_s = time.monotonic() + 60.0
                while "->" not in (logs / f"{name}.log").read_text(errors="replace"):
                    if children[name].poll() is not None or time.monotonic() > deadline_s:
                        raise RuntimeError(f"{name} did not start: "
                                           f"{(logs / f'{name}.log').read_text()[-2000:]}")
                    time.sleep(0.05)
            start("sim", ["robot.sim.sim_process", "--realtime", "--duration", str(duration_s),
                          "--deadline-report", str(report_path)])
            cpu_start = {name: _cpu_s(child.pid) for name, child in children.items()}
            wall_start_s = time.monotonic()
            children["sim"].wait(timeout=duration_s + 120.0)
            wall_s = time.monotonic() - wall_start_s
            cpu = {name: _cpu_s(child.pid) - cpu_start[name] for name, child in children.items()
                   if name != "sim" and child.poll() is None}
            if not report_path.exists():
                raise RuntimeError(f"sim wrote no report: {(logs / 'sim.log').read_text()[-2000:]}")
            # the sim is gone: its share comes from the parent's view of its children
            cpu["sim"] = cpu_share_of_waited_child()
            summary = json.loads(report_path.read_text())
        finally:
            for child in children.values():
                if child.poll() is None:
                    child.send_signal(signal.SIGTERM)
            for child in children.values():
                try:
                    child.wait(10.0)
                except subprocess.TimeoutExpired:
                    child.kill()
                    child.wait()
        shares = {name: value / wall_s for name, value in cpu.items()}
        return {"wall_s": wall_s, "cpu_share": shares, **summary}


def cpu_share_of_waited_child() -> float:
    """CPU seconds of the children this process has waited for (only the sim so far)."""
    usage = os.times()
    return usage.children_user + usage.children_system


def figures(result: dict[str, object]) -> list[Figure]:
    """The issue's target: at least 99.9 % of states answered within the period."""
    on_time = 1.0 - float(result["miss_rate"])  # type: ignore[arg-type]
    return [Figure("real time: states answered within 2 ms", 100.0 * on_time, "%", 99.9,
                   higher_is_better=True)]


def run(duration_s: float = DEFAULT_DURATION_S) -> dict[str, object]:
    """The measurement, inside a private network namespace (re-executing there if needed)."""
    if in_private_network():
        return measure(duration_s)
    script = str(Path(__file__).resolve())
    return result_in_private_network("realtime", script, ["--duration", str(duration_s)])


def main() -> None:
    parser = argparse.ArgumentParser(prog="bench realtime", description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="one JSON object")
    parser.add_argument("--duration", type=float, default=DEFAULT_DURATION_S, help="[s]")
    args = parser.parse_args()
    result = run(args.duration)
    if args.json:
        print(json.dumps({"result": result,
                          "figures": [f.as_json() for f in figures(result)]}))
        return
    print(f"{result['ticks']} ticks in {result['wall_s']:.1f} s; {result['misses']} missed the "
          f"2 ms deadline (miss rate {100 * float(result['miss_rate']):.3f} %)")  # type: ignore
    print("latency, sensors published -> command received [ms]: "
          + ", ".join(f"{label} {result[f'latency_{label}_ms']:.3f}"
                      for label in ("p50", "p90", "p99", "p999", "max")))
    shares = result["cpu_share"].items()  # type: ignore[attr-defined]
    print("CPU share of one core: " + ", ".join(f"{name} {100 * share:.0f} %"
                                                for name, share in shares))
    print(f"load average after the run: {' '.join(Path('/proc/loadavg').read_text().split()[:3])}")
    print()
    print_table(figures(result))


if __name__ == "__main__":
    main()
