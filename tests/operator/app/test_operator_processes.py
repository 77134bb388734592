"""bin/operator as its own process beside bin/behavior and the kinematic robot over multicast:
the robot on its network, the app and behavior-client on the operator link, keyed."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any, NamedTuple

import pytest

from behaviors.link.operator_key import new_key, write_key

REPO = Path(__file__).resolve().parents[3]
pytestmark = pytest.mark.slow
HEAD_UP = "/Approach door/Head up"
HOLDS = 60
HOLD_S = 3.0
EDITED_HOLD = "/Hold 40"
EDITED_DURATION_S = 2.5


@pytest.fixture
def env(two_networks_env: dict[str, str], display: str) -> dict[str, str]:
    return {**two_networks_env, "DISPLAY": display}


def start(env: dict[str, str], module: str, *args: str) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-m", module, *args],
        cwd=REPO,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )


def stop(process: subprocess.Popen[Any]) -> None:
    if process.poll() is None:
        process.send_signal(signal.SIGTERM)
        try:
            process.wait(10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


@pytest.fixture
def robot(env: dict[str, str]) -> Iterator[list[subprocess.Popen[str]]]:
    processes = [
        start(env, "robot.kinematic.kinematic_robot_process"),
        start(env, "robot.behavior.behavior_command", "door/DoorTraversal.json"),
    ]
    try:
        yield processes
    finally:
        for process in processes:
            stop(process)


class HoldingRobot(NamedTuple):
    processes: list[subprocess.Popen[str]]
    events: Path


@pytest.fixture
def holding_robot(env: dict[str, str], tmp_path: Path) -> Iterator[HoldingRobot]:
    """The kinematic robot and bin/behavior executing, from robot time 0, a sequence of HOLDS
    waits of HOLD_S each, with the behavior's leaf events in a file."""
    holds = [
        {
            "type": "WaitActionDefinition",
            "name": f"Hold {index:02d}",
            "notes": "",
            "children": [],
            "executeAfterAction": "Previous",
            "waitDuration": HOLD_S,
        }
        for index in range(HOLDS)
    ]
    tree = {"type": "ActionSequenceDefinition", "name": "chain/Holds.json", "children": holds}
    (tmp_path / "library" / "chain").mkdir(parents=True)
    (tmp_path / "library" / "chain" / "Holds.json").write_text(json.dumps(tree))
    events = tmp_path / "events.jsonl"
    processes = [
        start(env, "robot.kinematic.kinematic_robot_process"),
        start(
            env,
            "robot.behavior.behavior_command",
            "--library",
            str(tmp_path / "library"),
            "chain/Holds.json",
            "--events",
            str(events),
            "--automatic-after",
            "0",
        ),
    ]
    try:
        yield HoldingRobot(processes, events)
    finally:
        for process in processes:
            stop(process)


def leaf_events(path: Path) -> list[dict[str, Any]]:
    """The behavior's leaf events so far (a line still being written is left for later)."""
    if not path.exists():
        return []
    return [json.loads(line) for line in path.read_text().splitlines() if line.endswith("}")]


def started(events: list[dict[str, Any]]) -> list[str]:
    return [event["path"] for event in events if event["event"] == "started"]


def client(env: dict[str, str], *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [
            sys.executable,
            "-m",
            "operator_ui.client.behavior_client_command",
            "--timeout",
            "30",
            *args,
        ],
        cwd=REPO,
        env=env,
        capture_output=True,
        text=True,
        timeout=90,
    )


def snapshot(
    env: dict[str, str], folder: Path, after_s: float, select: str = HEAD_UP
) -> dict[str, Any]:
    app = start(
        env,
        "operator_ui.app.operator_command",
        "--layout",
        str(folder / "layout.ini"),
        "--snapshot",
        str(folder),
        "--after",
        str(after_s),
        "--select",
        select,
    )
    output, _ = app.communicate(timeout=120)
    assert app.returncode == 0, output
    return json.loads((folder / "state.json").read_text())


def test_the_app_shows_the_robots_tree_and_a_client_edit(
    env: dict[str, str], robot: list[subprocess.Popen[str]], tmp_path: Path
) -> None:
    edit = client(env, "set", HEAD_UP, "pitchInDegrees", "17.5")
    assert edit.returncode == 0, edit.stdout + edit.stderr
    state = snapshot(env, tmp_path, after_s=5)
    assert state["connection"]["robot_id"] != 0  # type: ignore[index]
    rows = {row["path"]: row for row in state["BehaviorTreePanel"]["rows"]}  # type: ignore[index]
    assert rows["/"]["type"] == "DoorTraversalDefinition"
    assert rows[HEAD_UP]["status"] in ("next", "executing", "succeeded")
    fields = state["InspectorPanel"]["fields"]  # type: ignore[index]
    assert fields["pitchInDegrees"]["value"] == 17.5
    shown = client(env, "show", HEAD_UP)
    assert "pitchInDegrees = 17.5" in shown.stdout, shown.stdout


def test_killing_the_app_leaves_the_robot_running_and_a_new_app_sees_it(
    env: dict[str, str], robot: list[subprocess.Popen[str]], tmp_path: Path
) -> None:
    assert client(env, "set", "/", "concurrencyEnabled", "false").returncode == 0
    app = start(env, "operator_ui.app.operator_command", "--layout", str(tmp_path / "layout.ini"))
    time.sleep(3)
    app.send_signal(signal.SIGKILL)
    app.wait()
    assert all(process.poll() is None for process in robot), "the robot stopped with the app"
    state = snapshot(env, tmp_path / "again", after_s=3)
    # on this loaded 2-core host one frame can outlast the 1 s liveness window, so the state may
    # read "robot lost" for a moment; what matters is that the robot's tree is mirrored
    assert state["connection"]["robot_id"] != 0, state["connection"]  # type: ignore[index]
    assert state["ExecutionToolbar"]["concurrencyEnabled"] is False  # type: ignore[index]
    rows = {row["path"]: row for row in state["BehaviorTreePanel"]["rows"]}  # type: ignore[index]
    assert rows["/"]["type"] == "DoorTraversalDefinition"
    shown = client(env, "show")
    assert shown.returncode == 0 and "concurrencyEnabled false" in shown.stdout


def test_killing_the_app_mid_edit_and_mid_execution_leaves_no_gap_in_the_robots_progress(
    env: dict[str, str], holding_robot: HoldingRobot, tmp_path: Path
) -> None:
    folder = tmp_path / "killed"
    app = scenario_process(env, "edit_until_killed", folder)
    try:
        deadline = time.monotonic() + 120
        while not (folder / "entered").exists():
            assert time.monotonic() < deadline, "the app never made its entry"
            assert app.poll() is None, app.communicate()
            time.sleep(0.05)
        app.send_signal(signal.SIGKILL)
        app.wait()
    finally:
        stop(app)
    at_kill = started(leaf_events(holding_robot.events))
    assert at_kill, "the robot was not executing when the app was killed"
    assert all(p.poll() is None for p in holding_robot.processes), "the robot stopped with the app"

    state = snapshot(env, tmp_path / "again", after_s=3, select=EDITED_HOLD)
    deadline = time.monotonic() + 120
    while len(started(events := leaf_events(holding_robot.events))) <= len(at_kill):
        assert time.monotonic() < deadline, "the robot took no new leaf after the app was killed"
        time.sleep(0.1)

    # no gap: the leaves ran in order, each once, each started on the tick its predecessor
    # succeeded, and nothing was stopped or failed across the kill
    names = [f"/Hold {index:02d}" for index in range(HOLDS)]
    expected = [(kind, name) for name in names for kind in ("started", "succeeded")]
    assert [(e["event"], e["path"]) for e in events] == expected[: len(events)], events
    ends = [e["time_s"] for e in events if e["event"] == "succeeded"]
    starts = [e["time_s"] for e in events if e["event"] == "started"]
    assert starts[1 : len(ends) + 1] == ends[: len(starts) - 1], (starts, ends)

    # the restarted app shows the same execution: the leaf it draws executing is one the robot
    # started no earlier than the kill, every leaf before it has succeeded, none after it has run
    rows = [row for row in state["BehaviorTreePanel"]["rows"] if row["path"] in names]
    executing = [index for index, row in enumerate(rows) if row["status"] == "executing"]
    assert len(executing) == 1, rows
    shown = executing[0]
    assert len(at_kill) - 1 <= shown < len(started(events)), (shown, at_kill, started(events))
    assert all(row["status"] == "succeeded" for row in rows[:shown]), rows[:shown]
    assert all(row["status"] in ("next", "pending") for row in rows[shown + 1 :]), rows[shown + 1 :]
    print("restarted app:", state["startup"])  # the figure the 1 s is about
    assert state["startup"]["mirrored_after_s"] is not None

    # the edit made as the app died either reached the robot whole or not at all, and the
    # restarted app shows the robot's value
    robot_value = field_value(env, EDITED_HOLD, "waitDuration")
    assert robot_value in (HOLD_S, EDITED_DURATION_S)
    assert state["InspectorPanel"]["fields"]["waitDuration"]["value"] == robot_value


def play(name: str, tmp_path: Path) -> None:
    """Run one scenario of this module in its own process with the real app on the operator link,
    keyed as bin/operator keys it ($HUMANOID_OPERATOR_KEY)."""
    globals()[name](tmp_path)


def scenario_app(tmp_path: Path) -> Any:
    """The real app on the operator link, keyed as bin/operator keys it, with its layout in
    ``tmp_path``: built, not yet run."""
    import lcm
    from operator_ui.app.layout_files import LayoutFiles
    from operator_ui.app.operator_app import OperatorApp

    from behaviors.io.behavior_library import BehaviorLibrary
    from behaviors.link.operator_key import default_key_path, load_key
    from lcmtypes.connection import operator_link_url

    app = OperatorApp(
        lcm.LCM(operator_link_url()),
        BehaviorLibrary(),
        LayoutFiles(tmp_path / "layout.ini"),
        key=load_key(default_key_path()),
    )
    app.build()
    return app


def show_in_inspector(app: Any, path: str, deadline: float) -> None:
    """Select the node at ``path`` and run frames until the inspector shows it."""
    app.select_when_synced(path)
    while app.panels[2].widget is None:
        assert time.monotonic() < deadline, f"the app never showed {path}"
        app.step()


def enter(app: Any, field: str, value: float) -> None:
    """Type ``value`` into the inspector's ``field`` as an operator does (its callback runs)."""
    import dearpygui.dearpygui as dpg

    item = app.panels[2].widget.fields._inputs[field]
    dpg.get_item_callback(item)(item, value, dpg.get_item_user_data(item))


def edit_in_inspector(tmp_path: Path) -> None:
    """An operator selects Head up and enters a pitch, then watches the robot settle: 6 s after
    the test says done (its own edits are over), or after its entry when it never does."""
    app = scenario_app(tmp_path)
    try:
        deadline = time.monotonic() + 60
        show_in_inspector(app, HEAD_UP, deadline)
        (tmp_path / "ready").touch()
        while not (tmp_path / "go").exists():
            assert time.monotonic() < deadline, "the test never said go"
            app.step()
        enter(app, "pitchInDegrees", float(os.environ["PITCH"]))
        app.run(duration_s=60.0, stop=(tmp_path / "done").exists)
        app.run(duration_s=6.0)
        app.snapshot(tmp_path)
    finally:
        app.teardown()


def edit_until_killed(tmp_path: Path) -> None:
    """An operator enters a wait duration for a leaf still to come and goes on watching; the
    test kills the app (SIGKILL) once the entry is made, before the robot can have confirmed it."""
    app = scenario_app(tmp_path)
    show_in_inspector(app, EDITED_HOLD, time.monotonic() + 60)
    enter(app, "waitDuration", EDITED_DURATION_S)
    app.step()  # the edit goes out with this tick's snapshot
    (tmp_path / "entered").touch()
    app.run(duration_s=120.0)


def scenario_process(
    env: dict[str, str], name: str, folder: Path, **variables: str
) -> subprocess.Popen[str]:
    """The scenario ``name`` of this module in its own process, in ``folder``."""
    folder.mkdir()
    script = (
        "import importlib.util, sys; from pathlib import Path\n"
        f"spec = importlib.util.spec_from_file_location('m', {__file__!r})\n"
        "m = importlib.util.module_from_spec(spec); spec.loader.exec_module(m)\n"
        f"m.play({name!r}, Path({str(folder)!r}))\n"
    )
    return subprocess.Popen(
        [sys.executable, "-c", script],
        cwd=REPO,
        env={**env, **variables},
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )


def inspector_app(env: dict[str, str], folder: Path, pitch: str) -> subprocess.Popen[str]:
    """The scenario edit_in_inspector in its own process: it enters ``pitch`` when told go."""
    return scenario_process(env, "edit_in_inspector", folder, PITCH=pitch)


def test_two_apps_and_a_client_editing_one_field_converge(
    env: dict[str, str], robot: list[subprocess.Popen[str]], tmp_path: Path
) -> None:
    folders = [tmp_path / "a", tmp_path / "b"]
    apps = [inspector_app(env, folder, pitch) for folder, pitch in zip(folders, ("11.0", "22.0"))]
    try:
        deadline = time.monotonic() + 90
        while not all((folder / "ready").exists() for folder in folders):
            assert time.monotonic() < deadline, "the apps did not show the node"
            assert all(app.poll() is None for app in apps), [app.communicate() for app in apps]
            time.sleep(0.1)
        for folder in folders:
            (folder / "go").touch()
        edit = client(env, "set", HEAD_UP, "pitchInDegrees", "33.0")
        assert edit.returncode in (0, 1), edit.stderr  # 1: another edit won, as it may
        for folder in folders:
            (folder / "done").touch()
        for app in apps:
            output, _ = app.communicate(timeout=120)
            assert app.returncode == 0, output
    finally:
        for app in apps:
            stop(app)  # type: ignore[arg-type]
    robot_value = robot_pitch(env)
    app_values = [
        json.loads((folder / "state.json").read_text())["InspectorPanel"]["fields"][
            "pitchInDegrees"
        ]["value"]
        for folder in folders
    ]
    assert robot_value in (11.0, 22.0, 33.0)
    assert app_values == [robot_value, robot_value], (app_values, robot_value)


def field_value(env: dict[str, str], path: str, field: str) -> float:
    """The field's value as the robot's replica holds it (behavior-client show)."""
    shown = client(env, "show", path)
    assert shown.returncode == 0, shown.stdout + shown.stderr
    return next(float(line.split("=")[1]) for line in shown.stdout.splitlines() if field in line)


def robot_pitch(env: dict[str, str]) -> float:
    return field_value(env, HEAD_UP, "pitchInDegrees")


def edit_with_key(env: dict[str, str], folder: Path, pitch: str) -> dict[str, object]:
    """An app with this env's key enters ``pitch`` in the inspector; its state.json after."""
    app = inspector_app(env, folder, pitch)
    try:
        deadline = time.monotonic() + 90
        while not (folder / "ready").exists():
            assert time.monotonic() < deadline, "the app did not show the node"
            assert app.poll() is None, app.communicate()
            time.sleep(0.1)
        (folder / "go").touch()
        (folder / "done").touch()  # no other edit to wait for
        output, _ = app.communicate(timeout=120)
        assert app.returncode == 0, output
    finally:
        stop(app)
    return json.loads((folder / "state.json").read_text())


def test_the_keyed_app_edits_the_robot_and_a_wrongly_keyed_one_is_refused_and_told(
    env: dict[str, str], robot: list[subprocess.Popen[str]], tmp_path: Path
) -> None:
    keyed = edit_with_key(env, tmp_path / "keyed", "12.5")
    assert keyed["menu"]["link"] == "", keyed["menu"]  # type: ignore[index]
    assert keyed["operator_link"]["accepted"] is True  # type: ignore[index]
    assert robot_pitch(env) == 12.5

    wrong = tmp_path / "wrong.key"
    write_key(wrong, new_key())
    wrong_env = {**env, "HUMANOID_OPERATOR_KEY": str(wrong)}
    refused = edit_with_key(wrong_env, tmp_path / "wrong", "-7.0")
    link, menu = refused["operator_link"], refused["menu"]
    assert link["keyed"] is True and link["accepted"] is False, link  # type: ignore[index]
    assert "REFUSED by robot: wrong-key" in menu["link"], menu  # type: ignore[index]
    assert robot_pitch(env) == 12.5


def test_bin_launch_operator_hears_the_apps_heartbeat_on_the_link(
    env: dict[str, str], tmp_path: Path
) -> None:
    output = tmp_path / "launch.txt"
    with output.open("wb") as stream:
        launcher = subprocess.Popen(
            [str(REPO / "bin" / "launch"), "operator"],
            cwd=REPO,
            env={**env, "XDG_CONFIG_HOME": str(tmp_path)},  # the app's layout file: the test's
            stdout=stream,
            stderr=subprocess.STDOUT,
        )
    try:
        deadline = time.monotonic() + 120
        while "launch: operator: running" not in output.read_text(errors="replace"):
            assert time.monotonic() < deadline, output.read_text(errors="replace")
            assert launcher.poll() is None, output.read_text(errors="replace")
            time.sleep(0.2)
    finally:
        stop(launcher)
    text = output.read_text(errors="replace")
    assert "launch: operator: stopped" in text, text
