"""A sim run recorded by bin/launch --record and exported by bin/export-mcap, read back."""

from __future__ import annotations

import signal
from collections import Counter
from pathlib import Path

import lcm
import pytest
from mcap.reader import make_reader

from lcmtypes import channels

from ..conftest import wait_for
from .conftest import REPO, Processes

pytestmark = pytest.mark.slow


def test_mcap_of_a_sim_run_has_every_channel_counts_and_foxglove_schemas(
    processes: Processes, tmp_path: Path
) -> None:
    log, out = tmp_path / "sim.lcmlog", tmp_path / "sim.mcap"
    lc = lcm.LCM(processes.url)
    clouds: list[bytes] = []
    lc.subscribe(channels.POINT_CLOUD, lambda _, data: clouds.append(data))
    launcher = processes.start(
        "launch", str(REPO / "bin" / "launch"), "sim", "--world", "door", "--tree",
        "look/LookAround.json", "--record", str(log),
    )

    def two_clouds() -> bool:
        lc.handle_timeout(50)
        return len(clouds) >= 2

    wait_for(two_clouds, 240, "perception to publish point clouds")
    assert processes.stop(launcher, signal.SIGINT) == 0, processes.output("launch")
    exported = processes.run("robot.logs.export_mcap_command", str(log), str(out), timeout_s=600)
    assert exported.returncode == 0, exported.stderr

    lcm_counts = Counter(event.channel for event in lcm.EventLog(str(log), "r"))
    with out.open("rb") as stream:
        summary = make_reader(stream).get_summary()
    assert summary is not None and summary.statistics is not None
    by_topic = {channel.topic: channel for channel in summary.channels.values()}
    counts = {
        summary.channels[channel_id].topic: count
        for channel_id, count in summary.statistics.channel_message_counts.items()
    }
    for channel, count in lcm_counts.items():
        assert summary.schemas[by_topic[channel].schema_id].encoding == "jsonschema", channel
        assert counts[channel] == count, channel
    schema = {topic: summary.schemas[c.schema_id].name for topic, c in by_topic.items()}
    assert schema["/tf"] == "foxglove.FrameTransforms"
    assert schema["/camera/color"] == "foxglove.RawImage"
    assert schema["/point_cloud"] == "foxglove.PointCloud"
    assert counts["/camera/color"] == lcm_counts[channels.CAMERA_COLOR] > 0
    assert counts["/point_cloud"] == lcm_counts[channels.POINT_CLOUD] >= 2
    assert counts["/tf"] >= lcm_counts[channels.ROBOT_STATE] > 0
