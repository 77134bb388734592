"""A restarted operator app: how soon it shows the robot's execution.

The kinematic robot and ``bin/behavior`` execute a long chain of waits on loopback multicast
inside a private network namespace, with the operator link keyed as on a robot. ``bin/operator``
is started again and again beside them (under a private Xvfb), each time writing its snapshot and
exiting. Each start reports, from the app's own clock: its first frame (Dear PyGui and the
renderer starting, the baseline of this run) and the first frame drawn with the robot's whole
tree and status mirrored. The issue's figure is the second minus the first: how long a running
app takes to show the execution, against the 1 s target. Each snapshot must show a leaf
executing and every leaf before it succeeded, or the start counts as not mirrored.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from figures import Figure, print_table
from private_run import result_in_private_network

from behaviors.link.operator_key import new_key, write_key
from lcmtypes.connection import OPERATOR_LINK_URL_VARIABLE
from robot.process.private_network import in_private_network
from robot.process.virtual_display import VirtualDisplay

REPO = Path(__file__).resolve().parents[1]
ROBOT_URL = "udpm://239.255.76.67:7667?ttl=0"
LINK_URL = "udpm://239.255.76.68:7668?ttl=0"
TARGET_S = 1.0
DEFAULT_STARTS = 5
HOLDS = 200
HOLD_S = 2.0
SNAPSHOT_AFTER_S = 2.0
ROBOT_START_TIMEOUT_S = 120.0


def write_chain(library: Path) -> str:
    """A sequence of HOLDS waits, long enough to outlast the run; its library name."""
    holds = [
        {"type": "WaitActionDefinition", "name": f"Hold {index:03d}", "waitDuration": HOLD_S}
        for index in range(HOLDS)
    ]
    (library / "bench").mkdir(parents=True)
    tree = {"type": "ActionSequenceDefinition", "name": "bench/Holds.json", "children": holds}
    (library / "bench" / "Holds.json").write_text(json.dumps(tree))
    return "bench/Holds.json"


def shows_the_execution(state: dict[str, object]) -> bool:
    """One leaf drawn executing, every leaf before it succeeded."""
    rows = [row for row in state["BehaviorTreePanel"]["rows"] if row["path"] != "/"]  # type: ignore[index]
    statuses = [row["status"] for row in rows]
    if statuses.count("executing") != 1:
        return False
    return all(status == "succeeded" for status in statuses[: statuses.index("executing")])


def wait_for_execution(events: Path, robot: list[subprocess.Popen[bytes]]) -> None:
    """Until the behavior has started its first leaf (its event log says so)."""
    deadline = time.monotonic() + ROBOT_START_TIMEOUT_S
    while not (events.exists() and events.read_text().strip()):
        if any(process.poll() is not None for process in robot):
            raise RuntimeError("the robot's processes ended before executing")
        if time.monotonic() > deadline:
            raise RuntimeError(f"the robot executed nothing in {ROBOT_START_TIMEOUT_S:g} s")
        time.sleep(0.1)


def measure(starts: int) -> dict[str, object]:
    """Starts the robot, then the app ``starts`` times one after another."""
    with tempfile.TemporaryDirectory(prefix="bench-operator-restart-") as folder:
        work = Path(folder)
        key = work / "operator.key"
        write_key(key, new_key())
        display = VirtualDisplay()
        env = {
            **os.environ,
            "LCM_DEFAULT_URL": ROBOT_URL,
            OPERATOR_LINK_URL_VARIABLE: LINK_URL,
            "HUMANOID_OPERATOR_KEY": str(key),
            "DISPLAY": display.name,
        }
        tree = write_chain(work / "library")
        robot: list[subprocess.Popen[bytes]] = []
        runs = []
        try:
            for args in (
                ["robot.kinematic.kinematic_robot_process"],
                [
                    "robot.behavior.behavior_command",
                    "--library",
                    str(work / "library"),
                    tree,
                    "--automatic-after",
                    "0",
                    "--events",
                    str(work / "events.jsonl"),
                ],
            ):
                with (work / f"{args[0]}.log").open("wb") as log:
                    robot.append(
                        subprocess.Popen(
                            [sys.executable, "-m", *args],
                            cwd=REPO,
                            env=env,
                            stdin=subprocess.DEVNULL,
                            stdout=log,
                            stderr=subprocess.STDOUT,
                        )
                    )
            wait_for_execution(work / "events.jsonl", robot)
            for index in range(starts):
                snapshot = work / f"start-{index}"
                app = subprocess.run(
                    [
                        sys.executable,
                        "-m",
                        "operator_ui.app.operator_command",
                        "--layout",
                        str(work / "layout.ini"),
                        "--snapshot",
                        str(snapshot),
                        "--after",
                        str(SNAPSHOT_AFTER_S),
                    ],
                    cwd=REPO,
                    env=env,
                    capture_output=True,
                    text=True,
                    timeout=300,
                )
                if app.returncode != 0:
                    raise RuntimeError(f"bin/operator failed:\n{app.stdout}{app.stderr}")
                state = json.loads((snapshot / "state.json").read_text())
                startup = state["startup"]
                runs.append(
                    {
                        "first_frame_s": startup["first_frame_after_s"],
                        "heard_s": startup["robot_heard_after_s"],
                        "mirrored_s": startup["mirrored_after_s"],
                        "shows_execution": shows_the_execution(state),
                    }
                )
        finally:
            for process in robot:
                process.terminate()
            for process in robot:
                try:
                    process.wait(10)
                except subprocess.TimeoutExpired:
                    process.kill()
                    process.wait()
            display.close()
    mirrored = [run for run in runs if run["mirrored_s"] is not None and run["shows_execution"]]
    after_first = [run["mirrored_s"] - run["first_frame_s"] for run in mirrored]
    return {
        "starts": runs,
        "mirrored": len(mirrored),
        "first_frame_median_s": statistics.median(run["first_frame_s"] for run in runs),
        "after_first_frame_median_s": statistics.median(after_first) if after_first else None,
        "after_first_frame_worst_s": max(after_first) if after_first else None,
    }


def figures(result: dict[str, object]) -> list[Figure]:
    """The issue's target: a restarted app shows the same execution within 1 s."""
    worst = result["after_first_frame_worst_s"]
    value = float("inf") if worst is None else float(worst)
    baseline = float(result["first_frame_median_s"])  # type: ignore[arg-type]
    return [
        Figure(
            "restarted app: first frame to the execution shown (worst)",
            value,
            "s",
            TARGET_S,
            ratio=value / baseline,
            baseline=f"the app's own start to its first frame {baseline:.2f} s",
        )
    ]


def run(starts: int = DEFAULT_STARTS) -> dict[str, object]:
    """The measurement, inside a private network namespace (re-executing there if needed)."""
    if in_private_network():
        return measure(starts)
    script = str(Path(__file__).resolve())
    return result_in_private_network("operator_restart", script, ["--starts", str(starts)])


def main() -> None:
    parser = argparse.ArgumentParser(
        prog="bench operator_restart", description=__doc__.splitlines()[0]
    )
    parser.add_argument("--json", action="store_true", help="one JSON object")
    parser.add_argument(
        "--starts", type=int, default=DEFAULT_STARTS, help=f"app starts (default {DEFAULT_STARTS})"
    )
    args = parser.parse_args()
    if args.starts < 1:
        parser.error("--starts must be at least 1")
    result = run(args.starts)
    if args.json:
        print(json.dumps({"result": result, "figures": [f.as_json() for f in figures(result)]}))
        return
    for index, start in enumerate(result["starts"]):  # type: ignore[arg-type]
        mirrored = "never" if start["mirrored_s"] is None else f"{start['mirrored_s']:.2f} s"
        heard = "never" if start["heard_s"] is None else f"{start['heard_s']:.2f} s"
        print(
            f"start {index}: first frame {start['first_frame_s']:.2f} s, robot heard {heard}, "
            f"mirrored {mirrored}, "
            f"execution shown: {'yes' if start['shows_execution'] else 'NO'}"
        )
    print(
        f"{result['mirrored']} of {len(result['starts'])} starts showed the execution; "  # type: ignore[arg-type]
        f"first frame median {result['first_frame_median_s']:.2f} s (the baseline)"
    )
    print_table(figures(result))


if __name__ == "__main__":
    main()
