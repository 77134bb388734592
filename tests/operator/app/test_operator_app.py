"""The operator app in this process against a robot replica on memq://, under Xvfb."""

from __future__ import annotations

import contextlib
import json
import os
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import cv2
import dearpygui.dearpygui as dpg
import lcm
import pytest
from operator_ui.app import window_tags
from operator_ui.app.dock_background import WINDOW_BG
from operator_ui.app.layout_files import DEFAULT_LAYOUT, LayoutFiles
from operator_ui.app.message_inbox import HISTORY_STEP_S
from operator_ui.app.operator_app import OperatorApp
from operator_ui.app.snapshot_writer import SCREENSHOT, STATE
from operator_ui.teleop.keyboard_walk import WalkDirection
from operator_ui.timeline.synthetic_run import write_synthetic_run

from behaviors.fields.replica_role import ReplicaRole
from behaviors.io.behavior_file_loader import BehaviorFileLoader
from behaviors.io.behavior_library import BehaviorLibrary
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.nodes.control.action_sequence_definition import ActionSequenceDefinition
from behaviors.nodes.motion.arm_action_definition import ArmActionDefinition
from behaviors.nodes.motion.leg_action_definition import LegActionDefinition
from behaviors.nodes.motion.pelvis_action_definition import PelvisActionDefinition
from behaviors.nodes.motion.screw_primitive_action_definition import (
    ScrewPrimitiveActionDefinition,
)
from behaviors.nodes.motion.spine_action_definition import SpineActionDefinition
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition
from behaviors.nodes.motion.walk_action_definition import WalkActionDefinition
from behaviors.nodes.scene.door_traversal_definition import DoorTraversalDefinition
from behaviors.sync.replica_link import ReplicaLink
from behaviors.sync.replica_loop import ReplicaLoop
from behaviors.sync.scene_replica import SceneReplica
from behaviors.sync.tree_replica import TreeReplica
from lcmtypes import (
    camera_image_t,
    channels,
    controller_status_t,
    detection_list_t,
    detection_t,
    footstep_list_t,
    heartbeat_t,
    link_refusal_t,
    operator_link_status_t,
    point_cloud_t,
    robot_state_estimate_t,
)
from tests.operator.conftest import run_scenario

TREE = "look/LookAround.json"


class Robot:
    """A robot replica on the same memq:// handle, ticked by the test."""

    def __init__(self, lc: lcm.LCM, root: NodeDefinition | None = None) -> None:
        self.replica = TreeReplica(ReplicaRole.ROBOT)
        self.scene = SceneReplica(self.replica)
        self.replica.replace_root(root or BehaviorFileLoader().load(TREE).root)
        start_s = time.monotonic()
        self.link = ReplicaLink(lc, self.replica, lambda: time.monotonic() - start_s, self.scene)
        self.loop = ReplicaLoop(self.link)


@contextlib.contextmanager
def running_app(tmp_path: Path) -> Iterator[tuple[OperatorApp, lcm.LCM]]:
    lc = lcm.LCM("memq://")
    operator = OperatorApp(lc, BehaviorLibrary(), LayoutFiles(tmp_path / "layout.ini"))
    operator.build()
    try:
        yield operator, lc
    finally:
        operator.teardown()


def play(name: str, tmp_path: Path) -> None:
    """Run one scenario of this module with a fresh app (in its own process)."""
    with running_app(tmp_path) as (app, lc):
        globals()[name](app, lc, tmp_path)


def run_until(app: OperatorApp, done: Callable[[], bool], robot: Robot | None = None) -> None:
    # generous: on a loaded host under Xvfb one frame can take most of a second
    deadline = time.monotonic() + 60
    while not done():
        assert time.monotonic() < deadline, "timed out"
        if robot is not None:
            robot.loop.sync.tick(robot.link.clock(), time.monotonic())
        app.step()


def rows(app: OperatorApp) -> dict[str, dict[str, object]]:
    return {row["path"]: row for row in app.state()["BehaviorTreePanel"]["rows"]}


def wait_lines(app: OperatorApp) -> list[dict[str, object]]:
    return app.state()["BehaviorTreePanel"]["wait_lines"]  # type: ignore[no-any-return]


def field_input(app: OperatorApp, name: str) -> int | str:
    widget = app.panels[2].widget  # type: ignore[attr-defined]
    assert widget is not None
    return widget.fields._inputs[name]  # the item an operator types into


def enter(item: int | str, value: object) -> None:
    """What pressing Enter in an input does: its callback with the typed value."""
    dpg.get_item_callback(item)(item, value, dpg.get_item_user_data(item))


def test_with_no_robot_the_app_waits_and_says_so(display: str, tmp_path: Path) -> None:
    run_scenario(__file__, "no_robot", tmp_path)


def no_robot(app: OperatorApp, lc: lcm.LCM, tmp_path: Path) -> None:
    for _ in range(3):
        app.step()
    # the twin draws the robot standing at the origin, not a black image
    run_until(app, lambda: app.state()["TwinPanel"]["mean_intensity"] > 0.05)
    # the logs sit behind the plots' tab: they are not drawn until their tab is in front
    logs = next(panel for panel in app.panels if panel.tag == window_tags.LOGS)
    draws = []
    logs.draw = lambda: draws.append(1)  # type: ignore[method-assign]
    for _ in range(5):
        app.step()
    assert not logs.visible() and draws == []
    dpg.focus_item(window_tags.LOGS)
    run_until(app, lambda: len(draws) >= 2)
    assert logs.visible()
    del logs.draw
    dpg.focus_item(window_tags.PLOTS)
    # the app's own heartbeat, heard back on its link: unkeyed, so degraded, and it says why
    run_until(app, lambda: bool(app.state()["SystemPanel"]["processes"]))
    app.snapshot(tmp_path / "snap")
    state = json.loads((tmp_path / "snap" / STATE).read_text())
    assert state["connection"]["state"] == "waiting for robot"
    assert state["menu"]["connection"] == "waiting for robot"
    assert state["BehaviorTreePanel"] == {
        "waiting": True,
        "rows": [],
        "wait_lines": [],
        "menu": {"shown": False, "path": None},
    }
    assert {"Behavior tree", "Execution", "Node inspector"} <= set(state["panels"])
    twin = state["TwinPanel"]
    assert twin["error"] == "" and twin["frames_rendered"] >= 1
    assert "nominal stance at the origin" in twin["status"]
    [own] = state["SystemPanel"]["processes"]
    assert (own["process"], own["pid"], own["health"]) == ("operator", str(os.getpid()), "degraded")
    assert own["last error"] == "UNKEYED: edits are sent unsigned"
    assert (tmp_path / "snap" / SCREENSHOT).stat().st_size > 1000
    # the dock space's own fill, hidden under the docked windows, is not drawn; the windows
    # still draw their background: an empty part of the inspector is the window colour
    assert state["dock_background_problem"] == ""
    assert set(state["docked_without_background"]) == {panel.tag for panel in app.panels}
    screenshot = cv2.imread(str(tmp_path / "snap" / SCREENSHOT))
    x, y, width, height = state["panels"]["Node inspector"]["rect"]
    assert tuple(screenshot[y + height - 5, x + width - 20][::-1]) == WINDOW_BG[:3]


def test_rows_scrolled_out_of_view_show_the_robot_when_scrolled_back(
    display: str, tmp_path: Path
) -> None:
    run_scenario(__file__, "scrolled_rows", tmp_path)


def scrolled_rows(app: OperatorApp, lc: lcm.LCM, tmp_path: Path) -> None:
    root = ActionSequenceDefinition(name="long.json")
    root.children = [WaitActionDefinition(name=f"wait {index}") for index in range(120)]
    robot = Robot(lc, root)
    run_until(app, lambda: app.client.synced() and "/wait 119" in rows(app), robot)
    tree = robot.replica.tree
    assert tree is not None
    first, last = tree.find("/wait 0"), tree.find("/wait 119")

    def drawn(node: Any) -> tuple[str, bool]:  # as on screen, not via state(): that updates all
        return dpg.get_item_label(f"row-{node.id}"), dpg.is_item_visible(f"row-{node.id}")

    run_until(app, lambda: drawn(first)[1] and not drawn(last)[1], robot)
    last.is_executing = True
    robot.replica.set_field(last.id, "name", "wait last")
    first.has_failed = True
    run_until(app, lambda: "wait last" in app.client.replica.tree.node(last.id).name, robot)
    run_until(app, lambda: drawn(first)[0].endswith("wait 0") and drawn(first)[1], robot)
    dpg.set_y_scroll("tree-rows", dpg.get_y_scroll_max("tree-rows"))
    # renamed since the last save: the row says so with its star
    run_until(app, lambda: drawn(last) == ("WaitAction  wait last *", True), robot)
    assert not drawn(first)[1]
    assert rows(app)["/wait last"]["status"] == "executing"
    assert rows(app)["/wait 0"]["status"] == "failed"  # state.json has every row, in view or not


def test_the_menu_says_when_the_app_is_unkeyed_and_when_the_robot_refuses_it(
    display: str, tmp_path: Path
) -> None:
    run_scenario(__file__, "refused", tmp_path)


def refused(app: OperatorApp, lc: lcm.LCM, tmp_path: Path) -> None:
    app.step()
    assert app.state()["menu"]["link"] == "UNKEYED: edits are sent unsigned"
    status = operator_link_status_t()
    status.utime, status.key_id = 1, "0123abcd"
    for sender_id in (app.client.replica.id + 1, app.client.replica.id):
        refusal = link_refusal_t()
        refusal.sender_id, refusal.channel, refusal.reason = sender_id, "BEHAVIOR_TREE", "unsigned"
        refusal.count, refusal.last_detail = 3, "a plain BEHAVIOR_TREE message: operators must sign"
        status.refusals.append(refusal)
    status.num_refusals = len(status.refusals)
    lc.publish(channels.OPERATOR_LINK_STATUS, status.encode())
    run_until(app, lambda: "REFUSED" in app.state()["menu"]["link"])
    state = app.state()
    assert state["menu"]["link"] == "UNKEYED: edits are sent unsigned | REFUSED by robot: unsigned"
    assert state["operator_link"]["refused"] == ["unsigned (3 BEHAVIOR_TREE)"]
    assert state["operator_link"]["accepted"] is False
    assert dpg.get_item_configuration("menu-link")["color"][0] > 0.9  # drawn in red


def test_the_tree_its_status_and_edits_both_ways(display: str, tmp_path: Path) -> None:
    run_scenario(__file__, "tree_and_edits", tmp_path)


def tree_and_edits(app: OperatorApp, lc: lcm.LCM, tmp_path: Path) -> None:
    robot = Robot(lc)
    run_until(app, lambda: app.client.synced() and "/Look left" in rows(app), robot)
    run_until(app, lambda: app.state()["connection"]["state"] == "connected", robot)
    # RDX's execute-after lines in the right margin: every leaf not after its previous one
    run_until(
        app, lambda: all(line["drawn"] for line in wait_lines(app)) and wait_lines(app), robot
    )
    assert [(line["leaf"], line["waits_for"], line["ends_at"]) for line in wait_lines(app)] == [
        ("/Turn torso left", "/Look left", "/Look left"),
        ("/Turn torso right", "/Scan left", "/Scan left"),
        ("/Square torso", "/Look up", "/Look up"),
    ]
    assert {line["lane"] for line in wait_lines(app)} == {0}  # none overlap: one lane
    tree = robot.replica.tree
    assert tree is not None
    look_left, look_right = tree.find("/Look left"), tree.find("/Look right")
    look_left.is_executing = True
    look_left.nominal_execution_duration, look_left.elapsed_execution_time = 2.0, 1.0
    look_right.has_failed = True
    run_until(app, lambda: rows(app)["/Look right"]["status"] == "failed", robot)
    assert rows(app)["/Look left"]["status"] == "executing"
    assert rows(app)["/Look left"]["progress"] == pytest.approx(0.5)

    app.ui.view.selected_id = look_left.id
    app.step()
    enter(field_input(app, "pitchInDegrees"), 12.5)
    assert app.state()["InspectorPanel"]["fields"]["pitchInDegrees"]["pending"]
    run_until(app, lambda: look_left.definition.pitch_in_degrees == 12.5, robot)
    run_until(
        app,
        lambda: not app.state()["InspectorPanel"]["fields"]["pitchInDegrees"]["pending"],
        robot,
    )
    shown = app.state()["InspectorPanel"]["fields"]["pitchInDegrees"]
    assert shown["value"] == 12.5 and shown["writer"] == "this operator"

    robot.replica.set_field(look_left.id, "yawInDegrees", -30.0)
    run_until(
        app,
        lambda: app.state()["InspectorPanel"]["fields"]["yawInDegrees"]["value"] == -30.0,
        robot,
    )
    assert app.state()["InspectorPanel"]["fields"]["yawInDegrees"]["writer"] == "the robot"

    enter(field_input(app, "trajectoryDuration"), -1.0)
    app.step()
    refused = app.state()["InspectorPanel"]["fields"]["trajectoryDuration"]
    assert "refused, not sent" in refused["note"] and "at least 0" in refused["note"]
    assert look_left.definition.trajectory_duration != -1.0


def test_a_lost_race_shows_the_winner_and_who_wrote_it(display: str, tmp_path: Path) -> None:
    run_scenario(__file__, "lost_race", tmp_path)


def lost_race(app: OperatorApp, lc: lcm.LCM, tmp_path: Path) -> None:
    robot = Robot(lc)
    run_until(app, lambda: app.client.synced() and "/Look left" in rows(app), robot)
    node = app.client.find("/Look left")
    app.ui.view.selected_id = node.id
    app.step()
    enter(field_input(app, "pitchInDegrees"), 5.0)  # stamped, not yet merged by the robot
    assert robot.replica.tree is not None
    robot_node = robot.replica.tree.node(node.id)
    robot.replica.now_s += 100.0  # a later write with the same number: the robot wins the race
    robot.replica.set_field(robot_node.id, "pitchInDegrees", 40.0)
    run_until(
        app,
        lambda: "won" in app.state()["InspectorPanel"]["fields"]["pitchInDegrees"]["note"],
        robot,
    )
    field = app.state()["InspectorPanel"]["fields"]["pitchInDegrees"]
    assert field["value"] == 40.0
    assert field["note"] == "a concurrent edit by the robot won"
    assert robot_node.definition.pitch_in_degrees == 40.0


def test_insert_delete_and_toolbar_reach_the_robot(display: str, tmp_path: Path) -> None:
    run_scenario(__file__, "insert_delete_toolbar", tmp_path)


def insert_delete_toolbar(app: OperatorApp, lc: lcm.LCM, tmp_path: Path) -> None:
    robot = Robot(lc)
    run_until(app, lambda: app.client.synced() and "/Look left" in rows(app), robot)
    assert robot.replica.tree is not None
    app.ui.view.selected_id = app.client.find("/Look left").id
    app.ui.view.insert_where = "after"
    app.step()
    dpg.get_item_callback("library-type-WaitActionDefinition")(
        "library-type-WaitActionDefinition", None, "WaitActionDefinition"
    )
    tree = robot.replica.tree
    run_until(app, lambda: any(state.name == "WaitAction" for state in tree), robot)
    paths = [tree.path_of(state) for state in tree]
    assert paths.index("/WaitAction") == paths.index("/Look left") + 1
    assert "/WaitAction" in rows(app)

    app.ui.editor.delete(app.client.find("/WaitAction").id)
    run_until(app, lambda: all(state.name != "WaitAction" for state in tree), robot)

    enter("exec-concurrencyEnabled", False)
    run_until(app, lambda: robot.replica.control.concurrency_enabled is False, robot)
    assert app.state()["ExecutionToolbar"]["concurrencyEnabled"] is False
    robot.replica.set_execution("automaticExecution", True)
    run_until(app, lambda: app.state()["ExecutionToolbar"]["automaticExecution"] is True, robot)
    assert app.state()["ExecutionToolbar"]["manual_step_enabled"] is False

    dpg.get_item_callback("exec-stop")()  # the Stop button: a one-shot request to the robot
    run_until(app, lambda: robot.replica.control.stop.pending == 1, robot)
    assert robot.replica.control.stop.take() and not robot.replica.control.stop.take()


def test_reset_layout_puts_the_default_back_and_restarts(display: str, tmp_path: Path) -> None:
    run_scenario(__file__, "layouts", tmp_path)


def window_section(layout: str, tag: int) -> str:
    start = layout.index(f"[Window][###{tag}]")
    return layout[start : layout.index("\n\n", start)]


def layouts(app: OperatorApp, lc: lcm.LCM, tmp_path: Path) -> None:
    path = tmp_path / "layout.ini"
    restarts: list[bool] = []
    app.restart = lambda: restarts.append(True)
    for _ in range(3):
        app.step()
    app.save_layout()
    assert "DockId=0x00000031" in window_section(
        path.read_text(), window_tags.INSPECTOR
    )  # docked on the right
    app.ui.view.reset_layout_requested = True
    app.step()
    assert restarts == [True]
    assert path.read_text() == DEFAULT_LAYOUT.read_text()


def restored_layout(app: OperatorApp, lc: lcm.LCM, tmp_path: Path) -> None:
    for _ in range(3):
        app.step()
    app.save_layout()
    restored = window_section((tmp_path / "layout.ini").read_text(), window_tags.INSPECTOR)
    assert "Pos=700,300" in restored and "DockId" not in restored, restored


def test_a_restarted_app_keeps_the_saved_layout(display: str, tmp_path: Path) -> None:
    path = tmp_path / "layout.ini"
    # the operator dragged the inspector out of its dock: a floating window at 700,300
    default = DEFAULT_LAYOUT.read_text()
    floating = f"[Window][###{window_tags.INSPECTOR}]\nPos=700,300\nSize=300,200\nCollapsed=0"
    path.write_text(default.replace(window_section(default, window_tags.INSPECTOR), floating))
    run_scenario(__file__, "restored_layout", tmp_path)


def other_panels(app: OperatorApp, lc: lcm.LCM, tmp_path: Path) -> None:
    robot = Robot(lc)
    run_until(app, lambda: app.client.synced(), robot)
    beat = heartbeat_t()
    beat.process_name, beat.hostname, beat.pid = "controller", "robot-host", 42
    beat.rate_hz, beat.expected_rate_hz, beat.health = 498.0, 500.0, 0
    lc.publish(channels.HEARTBEAT, beat.encode())
    image = camera_image_t()
    image.camera_name, image.width, image.height, image.encoding = "head", 8, 6, "rgb8"
    image.data = bytes([255, 0, 0] * 48)
    image.data_size, image.utime = len(image.data), 7
    lc.publish(channels.CAMERA_COLOR, image.encode())
    detections = detection_list_t()
    detections.utime, detections.image_width, detections.image_height = 7, 8, 6
    door = detection_t()
    door.class_name, door.confidence = "door_panel", 0.9
    door.x_min, door.y_min, door.x_max, door.y_max = 1.0, 1.0, 5.0, 4.0
    detections.detections, detections.num_detections = [door], 1
    lc.publish(channels.DETECTIONS, detections.encode())
    for mode, rejected in ((0, 0), (1, 2)):
        status = controller_status_t()
        status.mode, status.mode_reason = mode, "fall: pelvis at 0.41 m" if mode else ""
        status.commands_rejected, status.last_rejection = rejected, "CONTROLLER_ARM: NaN"
        status.qp_solve_time_s = 0.0002
        lc.publish(channels.CONTROLLER_STATUS, status.encode())
        deadline = time.monotonic() + HISTORY_STEP_S * 2
        while time.monotonic() < deadline:
            app.step()
    state_message = robot_state_estimate_t()
    state_message.utime = 5
    state_message.pelvis_pose.position.x, state_message.pelvis_pose.position.z = 0.5, 0.9
    state_message.pelvis_pose.orientation.w = 1.0
    state_message.joint_names, state_message.position = ["neck_yaw"], [0.3]
    state_message.velocity, state_message.num_joints = [0.0], 1
    lc.publish(channels.ROBOT_STATE, state_message.encode())
    robot.scene.put("DoorFrame", object_type="DOOR_FRAME", door_type="LEFT_PUSH")
    assert robot.replica.tree is not None
    robot.replica.tree.find("/Look left").log("WARN", "neck slow", 1.5)
    run_until(app, lambda: "DoorFrame" in app.state()["ScenePanel"]["objects"], robot)
    run_until(
        app, lambda: any("neck slow" in line for line in app.state()["LogsPanel"]["lines"]), robot
    )
    run_until(  # the app's own heartbeat, heard back (it goes out at 2 Hz)
        app,
        lambda: any(r["process"] == "operator" for r in app.state()["SystemPanel"]["processes"]),
        robot,
    )
    lc.publish(channels.HEARTBEAT, beat.encode())  # fresh: this host may be slow
    app.step()
    state = app.state()
    system = {row["process"]: row for row in state["SystemPanel"]["processes"]}
    controller = system["controller"]
    assert (controller["state"], controller["health"], controller["pid"]) == ("alive", "ok", "42")
    assert system["operator"]["pid"] == str(os.getpid())  # the app's own, beside the robot's
    camera = state["CameraPanel"]
    assert camera["image_size"] == [8, 6] and camera["mean_intensity"] == pytest.approx(1 / 3)
    assert camera["detections"] == [{"class": "door_panel", "box": [1.0, 1.0, 5.0, 4.0]}]
    lines = state["LogsPanel"]["lines"]
    assert any("Look left: neck slow" in line for line in lines)
    assert any("mode DAMPING: fall: pelvis at 0.41 m" in line for line in lines)
    assert any("refused 2 command(s): CONTROLLER_ARM: NaN" in line for line in lines)
    assert "LEFT_PUSH" in state["ScenePanel"]["objects"]["DoorFrame"]["text"]
    enter("scene-frozen-DoorFrame", True)
    run_until(app, lambda: robot.scene.objects["DoorFrame"].frozen, robot)
    robot.scene.put("Box", object_type="YOLO_ONLY")
    run_until(app, lambda: "Box" in app.state()["ScenePanel"]["objects"], robot)
    dpg.get_item_callback("scene-delete-Box")("scene-delete-Box", None, "Box")  # Delete clicked
    app.step()
    asked = app.state()["ScenePanel"]["objects"]["Box"]
    assert asked["text"].endswith("deleting: waiting for the robot")
    assert asked["delete_enabled"] is False
    run_until(app, lambda: "Box" not in app.state()["ScenePanel"]["objects"], robot)
    assert "Box" not in robot.scene.objects and "DoorFrame" in robot.scene.objects
    assert robot.scene.deleted_on_request == [("Box", app.client.replica.id)]
    assert state["PlotsPanel"]["qp/QP solve"] >= 1
    run_until(app, lambda: (app.state()["PlotsPanel"]["sync_kb_per_s"] or {}).get("sent"), robot)
    plots = app.state()["PlotsPanel"]
    assert plots["sync_kb_per_s"]["received"] > 0 and plots["bytes/received"] >= 1
    run_until(app, lambda: "robot at (0.50, 0.00) m" in app.state()["TwinPanel"]["status"], robot)
    run_until(app, lambda: app.state()["TwinPanel"]["mean_intensity"] > 0.01, robot)
    twin = app.state()["TwinPanel"]
    assert twin["error"] == "" and twin["frames_rendered"] >= 1

    sent: list[footstep_list_t] = []
    lc.subscribe(
        channels.CONTROLLER_FOOTSTEPS, lambda _c, data: sent.append(footstep_list_t.decode(data))
    )
    app.step()
    assert app.state()["TeleopPanel"]["status"] == "arm keyboard walking first"
    dpg.set_value("teleop-armed", True)
    app.step()
    assert app.state()["TeleopPanel"]["status"] == "armed: hold a key to walk"
    teleop = next(panel for panel in app.panels if type(panel).__name__ == "TeleopPanel")
    teleop.walk(WalkDirection(forward=1), app.inbox.latest(channels.ROBOT_STATE))  # W held
    teleop.walk(WalkDirection(), app.inbox.latest(channels.ROBOT_STATE))  # W released
    app.step()
    assert [message.num_footsteps for message in sent] == [2, 0]
    assert sent[0].footsteps[1].sole_pose.position.x == pytest.approx(0.7)
    robot.replica.set_execution("automaticExecution", True)
    run_until(
        app, lambda: "automatic execution is on" in app.state()["TeleopPanel"]["status"], robot
    )


def test_system_camera_logs_scene_plots_twin_and_teleop_panels(
    display: str, tmp_path: Path
) -> None:
    run_scenario(__file__, "other_panels", tmp_path)


def robot_silence(app: OperatorApp, lc: lcm.LCM, tmp_path: Path) -> None:
    robot = Robot(lc)
    run_until(app, lambda: app.client.synced() and "/Look left" in rows(app), robot)
    node = app.client.find("/Look left")
    deadline = time.monotonic() + 60.0  # the robot says nothing; every frame still returns
    while app.state()["connection"]["state"] != "robot lost":
        assert time.monotonic() < deadline, "the app never noticed the silent robot"
        app.step()
    app.ui.write_field(node.id, "pitchInDegrees", 9.0)  # an edit while the robot is away
    app.step()
    assert app.state()["BehaviorTreePanel"]["rows"], "the tree stays while the robot is away"
    assert robot.replica.tree is not None
    robot_node = robot.replica.tree.node(node.id)
    run_until(app, lambda: robot_node.definition.pitch_in_degrees == 9.0, robot)
    run_until(app, lambda: app.state()["connection"]["state"] == "connected", robot)


def test_a_silent_robot_never_stops_frames_and_local_edits_reach_it_later(
    display: str, tmp_path: Path
) -> None:
    run_scenario(__file__, "robot_silence", tmp_path)


def test_the_row_context_menu_renames_inserts_and_deletes(display: str, tmp_path: Path) -> None:
    run_scenario(__file__, "row_menu", tmp_path)


def row_menu(app: OperatorApp, lc: lcm.LCM, tmp_path: Path) -> None:
    robot = Robot(lc)
    run_until(app, lambda: app.client.synced() and "/Look left" in rows(app), robot)
    tree = robot.replica.tree
    assert tree is not None
    menu = app.tree_panel.menu
    menu.open(app.client.find("/Look left").id)  # what a right click on the row does
    app.step()
    assert app.state()["BehaviorTreePanel"]["menu"] == {"shown": True, "path": "/Look left"}
    assert app.state()["selected"] == app.client.find("/Look left").id
    dpg.get_item_callback("row-menu-insert-before")("row-menu-insert-before", None, "before")
    assert not menu.shown() and app.ui.view.library_open and app.ui.view.insert_where == "before"
    app.step()
    dpg.get_item_callback("library-type-WaitActionDefinition")(
        "library-type-WaitActionDefinition", None, "WaitActionDefinition"
    )
    run_until(app, lambda: any(state.name == "WaitAction" for state in tree), robot)
    paths = [tree.path_of(state) for state in tree]
    assert paths.index("/WaitAction") == paths.index("/Look left") - 1

    menu.open(app.client.find("/WaitAction").id)
    app.step()
    enter("row-menu-rename", "Pause first")
    run_until(app, lambda: any(state.name == "Pause first" for state in tree), robot)
    menu.open(app.client.find("/Pause first").id)
    dpg.get_item_callback("row-menu-delete")(
        "row-menu-delete", None, dpg.get_item_user_data("row-menu-delete")
    )
    run_until(app, lambda: all(state.name != "Pause first" for state in tree), robot)
    assert "/Pause first" not in rows(app) and not menu.shown()


def test_the_timeline_drives_the_twin_camera_and_plots_until_live(
    display: str, tmp_path: Path
) -> None:
    run_scenario(__file__, "timeline_panels", tmp_path)


def timeline_panels(app: OperatorApp, lc: lcm.LCM, tmp_path: Path) -> None:
    log = tmp_path / "run.lcmlog"
    write_synthetic_run(log, 6.0, edit_every_s=2.0)
    dpg.set_value("timeline-file", str(log))
    dpg.get_item_callback("timeline-open")()
    dpg.get_item_callback("timeline-time")("timeline-time", 4.6)
    run_until(app, lambda: "robot at (0.05, 0.00) m" in app.state()["TwinPanel"]["status"])
    run_until(app, lambda: app.state()["TwinPanel"]["mean_intensity"] > 0.01)
    app.snapshot(tmp_path / "log")
    state = json.loads((tmp_path / "log" / STATE).read_text())
    camera = state["CameraPanel"]  # the log's image of 4.0 s: every byte 120
    assert camera["image_size"] == [32, 24] and camera["status"] == "head 32x24, 0.6 s old"
    assert camera["mean_intensity"] == pytest.approx(120 / 255)
    assert camera["detections"] == [{"class": "door_panel", "box": [4.0, 2.0, 12.0, 20.0]}]
    plots = state["PlotsPanel"]
    assert plots["qp/QP solve"] == 138  # every controller status of the log up to 4.6 s
    assert plots["rates/behavior"] >= 20 and plots["sync/received per s"] >= 20
    assert state["TimelinePanel"]["time_s"] == 4.6
    markers = {marker["label"]: marker for marker in state["TwinPanel"]["markers"]}
    # the log's scene, not the live one (empty): tick 137's, the last before 4.6 s (each tick's
    # scene is logged 50 us after the tick)
    assert markers["DoorPanel"]["position"] == pytest.approx([1.0 + 0.1 * 137 / 30, 0.0, 1.0])
    assert (tmp_path / "log" / SCREENSHOT).stat().st_size > 1000
    for tag in (window_tags.CAMERA, window_tags.TIMELINE):  # the tabs behind, to look at
        dpg.focus_item(tag)
        app.step()
        app.step()
    app.snapshot(tmp_path / "log-camera")

    dpg.get_item_callback("timeline-time")("timeline-time", 1.1)  # scrubbing moves them all
    run_until(app, lambda: "robot at (0.01, 0.00) m" in app.state()["TwinPanel"]["status"])
    assert app.state()["CameraPanel"]["mean_intensity"] == pytest.approx(30 / 255)
    assert app.state()["PlotsPanel"]["qp/QP solve"] == 33
    labels = [marker["label"] for marker in app.state()["TwinPanel"]["markers"]]
    assert "DoorPanel" not in labels  # the log's robot perceived it only at 2 s

    dpg.get_item_callback("timeline-live")()
    run_until(app, lambda: "waiting for" in app.state()["TwinPanel"]["status"])
    app.snapshot(tmp_path / "live")
    state = json.loads((tmp_path / "live" / STATE).read_text())
    assert state["CameraPanel"]["status"] == f"waiting for {channels.CAMERA_COLOR}"
    assert state["CameraPanel"]["mean_intensity"] == 0.0
    assert state["CameraPanel"]["detections"] == []
    assert state["PlotsPanel"]["qp/QP solve"] == 0
    assert "DoorPanel" not in [marker["label"] for marker in state["TwinPanel"]["markers"]]


def test_the_twin_draws_footsteps_hand_goals_and_the_point_cloud(
    display: str, tmp_path: Path
) -> None:
    run_scenario(__file__, "twin_overlays", tmp_path)


def overlay_tree() -> NodeDefinition:
    root = ActionSequenceDefinition(name="twin")
    palm = {"x": 0.35, "y": -0.2, "z": 0.0, "yawInDegrees": 0.0}
    root.children = [
        WalkActionDefinition(name="Walk ahead", goal_pose={"x": 1.0, "yawInDegrees": 20.0}),
        ArmActionDefinition(
            name="Reach",
            side="RIGHT",
            mode="HAND_POSE",
            palm_parent_frame_name="Chest",
            palm_pose={**palm, "pitchInDegrees": 0.0, "rollInDegrees": 0.0},
        ),
        WalkActionDefinition(name="To door", parent_frame_name="DoorFrame"),
    ]
    return root


def twin(app: OperatorApp) -> dict[str, Any]:
    return app.state()["TwinPanel"]  # type: ignore[no-any-return]


def twin_overlays(app: OperatorApp, lc: lcm.LCM, tmp_path: Path) -> None:
    robot = Robot(lc, overlay_tree())
    run_until(app, lambda: app.client.synced() and "/Walk ahead" in rows(app), robot)
    tree = robot.replica.tree
    assert tree is not None
    walk, reach = tree.find("/Walk ahead"), tree.find("/Reach")

    app.ui.view.selected_id = walk.id  # a walk not started: its preview from the stance now
    run_until(app, lambda: any("preview of" in note for note in twin(app)["overlays"]), robot)
    shown = twin(app)
    steps = [m for m in shown["markers"] if m["label"].startswith("Walk ahead step")]
    assert len(steps) >= 4 and all(m["kind"] == "box" for m in steps)
    assert steps[-1]["position"][0] > 0.9  # the last steps square up at the goal, 1 m ahead
    assert shown["problems"] == []

    walk.is_executing = True  # the robot starts it: what it sent, not the preview
    walk.planned_footsteps = (
        {"side": "LEFT", "x": 0.3, "y": 0.1, "z": 0.0, "yawInDegrees": 0.0},
        {"side": "RIGHT", "x": 0.6, "y": -0.1, "z": 0.0, "yawInDegrees": 0.0},
    )
    walk.total_footsteps, walk.completed_footsteps = 2, 1
    app.ui.view.selected_id = reach.id  # the executing walk stays drawn beside the selection
    run_until(app, lambda: "Walk ahead: walking, step 1 of 2 done" in twin(app)["overlays"], robot)
    shown = twin(app)
    assert [m["position"][0] for m in shown["markers"] if "Walk ahead" in m["label"]] == [
        pytest.approx(0.3),
        pytest.approx(0.6),
    ]
    assert any(note.startswith("Reach: right palm goal at (") for note in shown["overlays"])
    assert {"Reach palm", "Reach palm origin"} <= {m["label"] for m in shown["markers"]}

    app.ui.view.selected_id = tree.find("/To door").id  # its frame is not in the scene
    run_until(app, lambda: bool(twin(app)["problems"]), robot)
    (problem,) = twin(app)["problems"]
    assert problem.startswith("To door: ") and "DoorFrame" in problem
    assert problem in dpg.get_value("twin-overlays")

    cloud = point_cloud_t()
    cloud.utime, cloud.frame_name, cloud.num_points = 9, "world", 3000
    cloud.x = [1.0 + 0.001 * index for index in range(3000)]
    cloud.y, cloud.z = [0.5] * 3000, [0.2] * 3000
    cloud.colors_size, cloud.colors_rgb = 9000, bytes([200, 100, 50] * 3000)
    lc.publish(channels.POINT_CLOUD, cloud.encode())
    run_until(app, lambda: twin(app)["cloud_points"] == 300, robot)
    run_until(app, lambda: twin(app)["cloud_points_rendered"] == 300, robot)  # in the image
    app.snapshot(tmp_path / "snap")
    state = json.loads((tmp_path / "snap" / STATE).read_text())
    assert state["TwinPanel"]["cloud_points"] == 300
    assert "point cloud: 300 points drawn" in dpg.get_value("twin-overlays")
    cloud.frame_name, cloud.utime = "Camera", 10
    lc.publish(channels.POINT_CLOUD, cloud.encode())
    run_until(app, lambda: twin(app)["cloud_points"] == 0, robot)
    assert any("frame 'Camera' is not drawn" in p for p in twin(app)["problems"])


def test_the_twin_draws_the_selection_frames_and_the_goals_of_other_leaves(
    display: str, tmp_path: Path
) -> None:
    run_scenario(__file__, "twin_frames_and_goals", tmp_path)


def goals_tree() -> NodeDefinition:
    root = ActionSequenceDefinition(name="goals")
    root.children = [
        ScrewPrimitiveActionDefinition(
            name="Turn lever", side="RIGHT", object_frame_name="Lever", rotation_in_degrees=-45.0
        ),
        LegActionDefinition(name="Lift foot", side="LEFT", foot_pose=dict(FOOT_POSE)),
        PelvisActionDefinition(name="Crouch"),
        SpineActionDefinition(name="Lean", mode="CHEST_POSE", chest_parent_frame_name="Levr"),
        DoorTraversalDefinition(name="Door"),
    ]
    return root


FOOT_POSE = {
    "x": 0.1,
    "y": 0.1,
    "z": 0.15,
    "yawInDegrees": 0.0,
    "pitchInDegrees": 0.0,
    "rollInDegrees": 0.0,
}


def twin_frames_and_goals(app: OperatorApp, lc: lcm.LCM, tmp_path: Path) -> None:
    robot = Robot(lc, goals_tree())
    at = dict(FOOT_POSE, x=1.5, y=0.0, z=0.0, yawInDegrees=180.0)
    robot.scene.put("DoorFrame", object_type="DOOR_FRAME", parent_frame_name="World", pose=at)
    lever = dict(FOOT_POSE, x=0.2, y=0.4, z=1.0)
    robot.scene.put("Lever", object_type="YOLO_ONLY", parent_frame_name="DoorFrame", pose=lever)
    run_until(app, lambda: app.client.synced() and "Lever" in app.client.scene.objects, robot)
    tree = robot.replica.tree
    assert tree is not None

    def select(path: str, done: Callable[[dict[str, Any]], bool]) -> dict[str, Any]:
        app.ui.view.selected_id = tree.find(path).id
        run_until(app, lambda: done(twin(app)), robot)
        app.snapshot(tmp_path / "snap")
        return json.loads((tmp_path / "snap" / STATE).read_text())["TwinPanel"]  # type: ignore[no-any-return]

    shown = select("/Turn lever", lambda t: any("Turn lever:" in n for n in t["overlays"]))
    assert shown["selected_frames"] == [
        {
            "field": "objectFrameName",
            "frame": "Lever",
            "resolved": True,
            "position": [pytest.approx(1.3), pytest.approx(-0.4), pytest.approx(1.0)],
            "problem": "",
        }
    ]
    labels = {marker["label"]: marker for marker in shown["markers"]}
    assert {"frame Lever x", "frame Lever y", "frame Lever z", "Turn lever screw axis"} <= set(
        labels
    )
    assert labels["Turn lever screw axis"]["kind"] == "arrow"
    assert "Turn lever path 11" in labels and "Turn lever palm goal" in labels
    assert shown["frames_line"] == "Turn lever refers to: Lever (objectFrameName)"
    assert "Turn lever: right palm -45 deg about" in dpg.get_value("twin-overlays")

    shown = select("/Lift foot", lambda t: any("Lift foot:" in n for n in t["overlays"]))
    (sole,) = [m for m in shown["markers"] if m["label"] == "Lift foot sole goal"]
    assert sole["position"][2] == pytest.approx(0.15 + 0.006, abs=0.02)  # above the ground
    assert [item["frame"] for item in shown["selected_frames"]] == ["MidFeetZUp"]

    shown = select("/Crouch", lambda t: any("Crouch: pelvis goal" in n for n in t["overlays"]))
    assert {"Crouch pelvis goal", "Crouch pelvis goal x"} <= {m["label"] for m in shown["markers"]}

    # a frame that does not resolve: said under the image and in state.json, nothing raised
    shown = select("/Lean", lambda t: bool(t["problems"]))
    (frame,) = shown["selected_frames"]
    assert frame["frame"] == "Levr" and frame["resolved"] is False
    assert "did you mean 'Lever'?" in frame["problem"]
    assert shown["frames_line"] == "Lean refers to: Levr (chestParentFrameName) does not resolve"
    assert shown["frames_line"] in dpg.get_value("twin-overlays")
    assert shown["problems"][0].startswith("Lean: unknown frame 'Levr'")

    # a door object's frames: the door frame and the frames under it, on a control node
    shown = select("/Door", lambda t: len(t["selected_frames"]) == 2)
    assert [(f["frame"], f["resolved"]) for f in shown["selected_frames"]] == [
        ("DoorFrame", True),
        ("Lever", True),
    ]
    assert {"frame DoorFrame x", "frame Lever z"} <= {m["label"] for m in shown["markers"]}
    assert shown["problems"] == [] and shown["error"] == ""
