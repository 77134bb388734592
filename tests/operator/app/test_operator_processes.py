"""bin/operator as its own process beside bin/behavior and the kinematic robot over multicast."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import lcm
import pytest

REPO = Path(__file__).resolve().parents[3]
pytestmark = pytest.mark.slow
HEAD_UP = "/Approach door/Head up"


@pytest.fixture
def url() -> str:
    candidate = f"udpm://239.255.76.67:{7900 + os.getpid() % 90}?ttl=0&recv_buf_size=4194304"
    try:
        lcm.LCM(candidate)
    except RuntimeError as error:
        pytest.skip(f"no LCM multicast here ({error}); bin/test runs in a private netns")
    return candidate


def start(url: str, display: str, module: str, *args: str) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-m", module, *args],
        cwd=REPO,
        env={**os.environ, "LCM_DEFAULT_URL": url, "DISPLAY": display},
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )


def stop(process: subprocess.Popen[str]) -> None:
    if process.poll() is None:
        process.send_signal(signal.SIGTERM)
        try:
            process.wait(10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


@pytest.fixture
def robot(url: str, display: str) -> Iterator[list[subprocess.Popen[str]]]:
    processes = [
        start(url, display, "robot.kinematic.kinematic_robot_process"),
        start(url, display, "robot.behavior.behavior_command", "door/DoorTraversal.json"),
    ]
    try:
        yield processes
    finally:
        for process in processes:
            stop(process)


def client(url: str, *args: str) -> subprocess.CompletedProcess[str]:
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
        env={**os.environ, "LCM_DEFAULT_URL": url},
        capture_output=True,
        text=True,
        timeout=90,
    )


def snapshot(url: str, display: str, folder: Path, after_s: float) -> dict[str, object]:
    app = start(
        url,
        display,
        "operator_ui.app.operator_command",
        "--layout",
        str(folder / "layout.ini"),
        "--snapshot",
        str(folder),
        "--after",
        str(after_s),
        "--select",
        HEAD_UP,
    )
    output, _ = app.communicate(timeout=120)
    assert app.returncode == 0, output
    return json.loads((folder / "state.json").read_text())


def test_the_app_shows_the_robots_tree_and_a_client_edit(
    url: str, display: str, robot: list[subprocess.Popen[str]], tmp_path: Path
) -> None:
    edit = client(url, "set", HEAD_UP, "pitchInDegrees", "17.5")
    assert edit.returncode == 0, edit.stdout + edit.stderr
    state = snapshot(url, display, tmp_path, after_s=5)
    assert state["connection"]["robot_id"] != 0  # type: ignore[index]
    rows = {row["path"]: row for row in state["BehaviorTreePanel"]["rows"]}  # type: ignore[index]
    assert rows["/"]["type"] == "DoorTraversalDefinition"
    assert rows[HEAD_UP]["status"] in ("next", "executing", "succeeded")
    fields = state["InspectorPanel"]["fields"]  # type: ignore[index]
    assert fields["pitchInDegrees"]["value"] == 17.5
    shown = client(url, "show", HEAD_UP)
    assert "pitchInDegrees = 17.5" in shown.stdout, shown.stdout


def test_killing_the_app_leaves_the_robot_running_and_a_new_app_sees_it(
    url: str, display: str, robot: list[subprocess.Popen[str]], tmp_path: Path
) -> None:
    assert client(url, "set", "/", "concurrencyEnabled", "false").returncode == 0
    app = start(
        url, display, "operator_ui.app.operator_command", "--layout", str(tmp_path / "layout.ini")
    )
    time.sleep(3)
    app.send_signal(signal.SIGKILL)
    app.wait()
    assert all(process.poll() is None for process in robot), "the robot stopped with the app"
    state = snapshot(url, display, tmp_path / "again", after_s=3)
    # on this loaded 2-core host one frame can outlast the 1 s liveness window, so the state may
    # read "robot lost" for a moment; what matters is that the robot's tree is mirrored
    assert state["connection"]["robot_id"] != 0, state["connection"]  # type: ignore[index]
    assert state["ExecutionToolbar"]["concurrencyEnabled"] is False  # type: ignore[index]
    rows = {row["path"]: row for row in state["BehaviorTreePanel"]["rows"]}  # type: ignore[index]
    assert rows["/"]["type"] == "DoorTraversalDefinition"
    shown = client(url, "show")
    assert shown.returncode == 0 and "concurrencyEnabled false" in shown.stdout


def play(name: str, tmp_path: Path) -> None:
    """Run one scenario of this module in its own process with the real app on LCM_DEFAULT_URL."""
    globals()[name](tmp_path)


def edit_in_inspector(tmp_path: Path) -> None:
    """An operator selects Head up and enters a pitch, then watches until the robot settles."""
    from operator_ui.app.layout_files import LayoutFiles
    from operator_ui.app.operator_app import OperatorApp

    from behaviors.io.behavior_library import BehaviorLibrary

    app = OperatorApp(lcm.LCM(), BehaviorLibrary(), LayoutFiles(tmp_path / "layout.ini"))
    app.build()
    try:
        app.select_when_synced(HEAD_UP)
        deadline = time.monotonic() + 60
        while app.panels[2].widget is None:  # type: ignore[attr-defined]
            assert time.monotonic() < deadline, "the app never showed Head up"
            app.step()
        (tmp_path / "ready").touch()
        while not (tmp_path / "go").exists():
            assert time.monotonic() < deadline, "the test never said go"
            app.step()
        item = app.panels[2].widget.fields._inputs["pitchInDegrees"]  # type: ignore[attr-defined]
        import dearpygui.dearpygui as dpg

        dpg.get_item_callback(item)(item, float(os.environ["PITCH"]), dpg.get_item_user_data(item))
        app.run(duration_s=6.0)
        app.snapshot(tmp_path)
    finally:
        app.teardown()


def test_two_apps_and_a_client_editing_one_field_converge(
    url: str, display: str, robot: list[subprocess.Popen[str]], tmp_path: Path
) -> None:
    folders = [tmp_path / "a", tmp_path / "b"]
    apps = []
    for folder, pitch in zip(folders, ("11.0", "22.0")):
        folder.mkdir()
        script = (
            "import importlib.util, sys; from pathlib import Path\n"
            f"spec = importlib.util.spec_from_file_location('m', {__file__!r})\n"
            "m = importlib.util.module_from_spec(spec); spec.loader.exec_module(m)\n"
            f"m.play('edit_in_inspector', Path({str(folder)!r}))\n"
        )
        apps.append(
            subprocess.Popen(
                [sys.executable, "-c", script],
                cwd=REPO,
                env={**os.environ, "LCM_DEFAULT_URL": url, "DISPLAY": display, "PITCH": pitch},
                stdout=subprocess.PIPE,
                stderr=subprocess.STDOUT,
                text=True,
            )
        )
    try:
        deadline = time.monotonic() + 90
        while not all((folder / "ready").exists() for folder in folders):
            assert time.monotonic() < deadline, "the apps did not show the node"
            assert all(app.poll() is None for app in apps), [app.communicate() for app in apps]
            time.sleep(0.1)
        for folder in folders:
            (folder / "go").touch()
        edit = client(url, "set", HEAD_UP, "pitchInDegrees", "33.0")
        assert edit.returncode in (0, 1), edit.stderr  # 1: another edit won, as it may
        for app in apps:
            output, _ = app.communicate(timeout=120)
            assert app.returncode == 0, output
    finally:
        for app in apps:
            stop(app)  # type: ignore[arg-type]
    shown = client(url, "show", HEAD_UP)
    robot_value = next(
        float(line.split("=")[1]) for line in shown.stdout.splitlines() if "pitchInDegrees" in line
    )
    app_values = [
        json.loads((folder / "state.json").read_text())["InspectorPanel"]["fields"][
            "pitchInDegrees"
        ]["value"]
        for folder in folders
    ]
    assert robot_value in (11.0, 22.0, 33.0)
    assert app_values == [robot_value, robot_value], (app_values, robot_value)
