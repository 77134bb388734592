"""A kinematic run of a library behavior recorded with bin/record, then played back.

The run: kinematic robot, behavior process, recorder and a live ``behavior-client watch``; an
operator edit (``automaticExecution true``) starts the tree. The log must replay into a watcher
with the same status transitions, read in LCM's own tools, and let a late client rebuild the
whole tree from the stream alone.
"""

from __future__ import annotations

import os
import re
import signal
import subprocess
from collections.abc import Iterator
from pathlib import Path
from typing import NamedTuple

import lcm
import pytest
from operator_ui.client.tree_printer import changes, view
from operator_ui.timeline.log_index import LogIndex
from operator_ui.timeline.timeline import Timeline
from operator_ui.timeline.timeline_event import EventKind

from behaviors.fields.replica_role import ReplicaRole
from behaviors.io import BehaviorFileLoader
from behaviors.sync import tree_message_codec as codec
from behaviors.sync.tree_replica import KEYFRAME_TICKS, TreeReplica
from lcmtypes.build import find_lcm_tools
from robot.logs.log_sidecar import LogSidecar
from tests.lcm_multicast import multicast_url

from ...operator.timeline.test_timeline import picture, reference_pictures
from ..conftest import wait_for
from .conftest import REPO, Processes

pytestmark = pytest.mark.slow
TREE = "look/LookAround.json"
CLIENT = "operator_ui.client.behavior_client_command"
MARK_CHANNEL = "TEST_LOG_MARK"
STATUS = re.compile(r"^(/.*): status (isNextForExecution|isExecuting|hasFailed) (\S+) -> (\S+)$")


class RecordedRun(NamedTuple):
    log: Path
    live_watch: str


def transitions(watch_output: str) -> dict[str, list[tuple[str, str]]]:
    """Node path -> the (flag, new value) changes a watcher printed, in order."""
    per_node: dict[str, list[tuple[str, str]]] = {}
    for line in watch_output.splitlines():
        match = STATUS.match(line)
        if match:
            per_node.setdefault(match[1], []).append((match[2], match[4]))
    return per_node


def logged_transitions(log: Path) -> dict[str, list[tuple[str, str]]]:
    """What a watcher would print from the robot's tree messages the log holds, each merged
    as it comes (as ``behavior-client watch`` does)."""
    replica = TreeReplica(ReplicaRole.OPERATOR)
    lines: list[str] = []
    before = None
    for event in lcm.EventLog(str(log), "r"):
        if event.channel != "BEHAVIOR_TREE":
            continue
        snapshot = codec.decode(event.data)
        if snapshot.sender_role is not ReplicaRole.ROBOT:
            continue
        replica.receive(snapshot)
        replica.apply_received(event.timestamp * 1e-6)
        if replica.tree is None:
            continue
        after = view(replica)
        if before is not None:
            lines += changes(before, after)
        before = after
    return transitions("\n".join(lines))


def robot_messages_lost(log: Path) -> int:
    """How many of the robot's tree messages the recorder missed (gaps in update numbers)."""
    numbers = [
        snapshot.update_number
        for event in lcm.EventLog(str(log), "r")
        if event.channel == "BEHAVIOR_TREE"
        and (snapshot := codec.decode(event.data)).sender_role is ReplicaRole.ROBOT
    ]
    return numbers[-1] - numbers[0] + 1 - len(set(numbers))


def in_order_within(part: list[tuple[str, str]], whole: list[tuple[str, str]]) -> bool:
    """Whether ``part`` is ``whole`` with some items left out."""
    remaining = iter(whole)
    return all(item in remaining for item in part)


def last_leaf_done(output: str) -> bool:
    return "/Square torso: status isExecuting true -> false" in output


@pytest.fixture(scope="module")
def recorded_run(tmp_path_factory: pytest.TempPathFactory) -> Iterator[RecordedRun]:
    folder = tmp_path_factory.mktemp("run")
    run = Processes(multicast_url(7300 + os.getpid() % 200), folder)
    log = folder / "run.lcmlog"
    try:
        run.start("kinematic", "robot.kinematic.kinematic_robot_process")
        run.start("behavior", "robot.behavior.behavior_command", TREE)
        recorder = run.start("record", "robot.logs.record_command", str(log))
        watcher = run.start("watch", CLIENT, "--timeout", "240", "watch")  # a loaded host
        wait_for(lambda: "Look left" in run.output("watch"), 240, "the watcher to see the tree")
        started = run.run(CLIENT, "--timeout", "20", "set", "/", "automaticExecution", "true")
        assert started.returncode == 0, started.stdout + started.stderr
        wait_for(lambda: last_leaf_done(run.output("watch")), 300, "the behavior to finish")
        # the robot published the last leaf's end before its bridge passed it to the watcher: a
        # mark published now reaches the recorder after it, so once the log holds the mark it
        # holds the end too (a loaded host can leave the recorder seconds behind)
        marker = lcm.LCM(run.url)

        def log_holds_the_mark() -> bool:
            marker.publish(MARK_CHANNEL, b"end")
            return MARK_CHANNEL.encode() in log.read_bytes()

        wait_for(log_holds_the_mark, 120, "the recorder to write what came before the end")
        assert run.stop(recorder, signal.SIGINT) == 0, run.output("record")
        run.stop(watcher)
        yield RecordedRun(log, run.output("watch"))
    finally:
        run.stop_all()


def test_the_log_is_a_standard_event_log_with_its_sidecar(recorded_run: RecordedRun) -> None:
    channels = {event.channel for event in lcm.EventLog(str(recorded_run.log), "r")}
    robot_ids = {
        snapshot.sender_id
        for event in lcm.EventLog(str(recorded_run.log), "r")
        if event.channel == "BEHAVIOR_TREE"
        and (snapshot := codec.decode(event.data)).sender_role == 0
    }
    sidecar = LogSidecar.read(LogSidecar.path_for(recorded_run.log))

    assert {"BEHAVIOR_TREE", "ROBOT_STATE", "HEARTBEAT", "CONTROLLER_STATUS"} <= channels
    assert sidecar.log_file == "run.lcmlog" and sidecar.channels == ".*"
    assert sidecar.stopped_s is not None and sidecar.stopped_s > sidecar.started_s
    assert re.fullmatch(r"[0-9a-f]{40}(-dirty)?|unknown", sidecar.git_revision)
    assert {"kinematic-robot", "behavior"} <= {process.name for process in sidecar.processes}
    assert sidecar.robot_ids == sorted(robot_ids) and len(robot_ids) == 1


def test_replay_shows_the_same_status_transitions_as_live(
    recorded_run: RecordedRun, processes: Processes
) -> None:
    live = transitions(recorded_run.live_watch)
    lc = lcm.LCM(processes.url)
    heard: list[bytes] = []
    lc.subscribe("BEHAVIOR_TREE", lambda _, data: heard.append(data))
    # a log holds the robot network's traffic: no bridge replays it onto the operator link
    watcher = processes.start("watch", CLIENT, "--robot-network", "--timeout", "240", "watch")

    def watcher_publishes() -> bool:  # then it is subscribed too
        lc.handle_timeout(50)
        return bool(heard)

    wait_for(watcher_publishes, 120, "the watcher to start")

    replayed = processes.run("robot.logs.replay_command", str(recorded_run.log), timeout_s=300)
    # what the replay can show is what the log holds: on a loaded host lcm-logger misses some
    # of the robot's messages (its queue fills while it waits for a core), and a flag that was
    # set for one robot tick only is then not in the log at all
    logged = logged_transitions(recorded_run.log)
    try:  # the watcher may still be working through the last messages
        wait_for(lambda: transitions(processes.output("watch")) == logged, 30, "the same output")
    except AssertionError:
        pass  # the assertion below shows the difference
    processes.stop(watcher)

    assert replayed.returncode == 0, replayed.stderr
    assert len(live) == 9 and all(live.values())
    assert transitions(processes.output("watch")) == logged
    assert logged.keys() == live.keys()
    assert all(in_order_within(logged[path], live[path]) for path in live), (logged, live)
    if robot_messages_lost(recorded_run.log) == 0:
        assert logged == live


def test_a_client_started_mid_logplayer_replay_has_every_name_within_a_keyframe(
    recorded_run: RecordedRun, processes: Processes
) -> None:
    lc = lcm.LCM(processes.url)
    seen: list[int] = []
    lc.subscribe("BEHAVIOR_TREE", lambda _, data: seen.append(codec.decode(data).update_number))
    robot_ticks = sum(
        1
        for event in lcm.EventLog(str(recorded_run.log), "r")
        if event.channel == "BEHAVIOR_TREE" and codec.decode(event.data).sender_role == 0
    )
    tools = find_lcm_tools()
    player = processes.start(
        "logplayer", str(tools.lcm_logplayer), f"--lcm-url={processes.url}", str(recorded_run.log)
    )

    def halfway() -> bool:
        lc.handle_timeout(50)
        return bool(seen) and max(seen) >= robot_ticks // 2

    wait_for(halfway, 60, "the player to reach the middle of the log")
    keyframe_s = KEYFRAME_TICKS / 30.0
    shown = processes.run(CLIENT, "--timeout", str(keyframe_s + 3.0), "show", timeout_s=30)
    processes.stop(player, signal.SIGINT)

    assert shown.returncode == 0, shown.stdout + shown.stderr
    names = [state.name for state in BehaviorFileLoader().load(TREE).root.walk()]
    lines = shown.stdout.splitlines()
    for name, line in zip(names, lines):
        assert re.search(rf"(^|── ){re.escape(name)}  \[", line), (name, shown.stdout)
    assert any(line.startswith("execution: automaticExecution true") for line in lines), (
        shown.stdout
    )


def test_the_logplayer_reads_the_whole_file(recorded_run: RecordedRun) -> None:
    tools = find_lcm_tools()
    played = subprocess.run(
        [str(tools.lcm_logplayer), "--speed=1000", "--lcm-url=memq://", str(recorded_run.log)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert played.returncode == 0, played.stderr


def test_bin_log_player_opens_lcms_player_gui_and_plays_the_log(
    recorded_run: RecordedRun, processes: Processes, tmp_path: Path
) -> None:
    display = 50 + os.getpid() % 400
    processes.start("xvfb", "/usr/bin/Xvfb", f":{display}", "-screen", "0", "800x600x24")
    wait_for(lambda: Path(f"/tmp/.X11-unix/X{display}").exists(), 30, "Xvfb")
    lc = lcm.LCM(processes.url)
    trees: list[bytes] = []
    lc.subscribe("BEHAVIOR_TREE", lambda _, data: trees.append(data))
    # the player's display goes in its own environment: this process's DISPLAY may be the
    # operator tests' virtual display, set for the whole session
    processes.start(
        "log-player",
        str(REPO / "bin" / "log-player"),
        str(recorded_run.log),
        f"--lcm-url={processes.url}",
        env={"DISPLAY": f":{display}"},
    )

    def playing() -> bool:
        lc.handle_timeout(50)
        return len(trees) >= 30

    wait_for(playing, 90, "the GUI player to publish the log's BEHAVIOR_TREE")
    assert "Total seconds" in processes.output("log-player")
    codec.decode(trees[-1])  # the bytes are the recorded ones


def test_the_timeline_of_the_recorded_run_is_what_a_replica_fed_the_log_builds(
    recorded_run: RecordedRun,
) -> None:
    timeline = Timeline(LogIndex(recorded_run.log))
    duration_s = timeline.index.duration_s
    times = [duration_s * fraction for fraction in (0.0, 0.1, 0.25, 0.4, 0.5, 0.6, 0.75, 0.9, 1.0)]
    expected = reference_pictures(recorded_run.log, times)

    for time_s in times:
        assert picture(timeline.tree_at(time_s)) == expected[time_s], f"at {time_s} s"
    events = timeline.index.events
    assert any("execution automaticExecution True" in event.description for event in events)
    started = [event.description for event in events if event.kind is EventKind.LEAF_START]
    assert started[:2] == ["/Look left", "/Turn torso left"]
