"""Tests of log replay: the window, the channel filter, pacing by speed, looping, bad input."""

from __future__ import annotations

from pathlib import Path

import lcm
import pytest

from robot.logs.log_replayer import (
    LogReplayer,
    LogReplayError,
    ReplayWindow,
    open_log,
    windowed_events,
)

START_US = 1_700_000_000_000_000


def write_log(path: Path, events: list[tuple[float, str]]) -> Path:
    log = lcm.EventLog(str(path), "w")
    for offset_s, channel in events:
        log.write_event(START_US + round(offset_s * 1e6), channel, f"{channel}@{offset_s}".encode())
    log.close()
    return path


@pytest.fixture
def log_path(tmp_path: Path) -> Path:
    events = [(0.1 * index, "A" if index % 2 == 0 else "B") for index in range(50)]
    return write_log(tmp_path / "run.lcmlog", events)


class FakeClock:
    def __init__(self) -> None:
        self.now_s = 100.0

    def __call__(self) -> float:
        return self.now_s

    def sleep(self, duration_s: float) -> None:
        self.now_s += duration_s


class Recorder:
    def __init__(self, clock: FakeClock) -> None:
        self.clock = clock
        self.sent: list[tuple[float, str, bytes]] = []

    def publish(self, channel: str, data: bytes) -> None:
        self.sent.append((self.clock(), channel, data))


def test_window_and_filter_pick_the_events_between_start_and_end(log_path: Path) -> None:
    log = open_log(log_path)
    window = ReplayWindow(start_s=1.0, end_s=2.0, channels="A")

    picked = [(round(offset_s, 6), e.channel) for offset_s, e in windowed_events(log, window)]

    assert picked == [(round(0.1 * index, 6), "A") for index in range(10, 21, 2)]


def test_events_go_out_at_their_recorded_pace_over_speed(log_path: Path) -> None:
    clock = FakeClock()
    lc = Recorder(clock)
    replayer = LogReplayer(
        lc, open_log(log_path), ReplayWindow(start_s=2.0, speed=4.0), monotonic=clock,
        sleep=clock.sleep,
    )

    assert replayer.run() == 30
    times = [sent_s - 100.0 for sent_s, _, _ in lc.sent]
    expected = [(0.1 * index - 2.0) / 4.0 for index in range(20, 50)]
    assert times == pytest.approx(expected, abs=1e-6)
    assert lc.sent[0][2] == b"A@2.0"


def test_loop_starts_over_until_stopped(log_path: Path) -> None:
    clock = FakeClock()
    lc = Recorder(clock)
    replayer = LogReplayer(
        lc, open_log(log_path), ReplayWindow(end_s=0.45), loop=True, monotonic=clock,
        sleep=clock.sleep,
    )
    original = lc.publish

    def publish(channel: str, data: bytes) -> None:
        original(channel, data)
        if len(lc.sent) == 12:
            replayer.stop()

    lc.publish = publish  # type: ignore[method-assign]
    replayer.run()

    payloads = [data for _, _, data in lc.sent]
    assert payloads[:5] == payloads[5:10]
    assert [data[:1] for data in payloads[:5]] == [b"A", b"B", b"A", b"B", b"A"]
    assert payloads[10:] == payloads[:2]
    assert replayer.passes == 2


@pytest.mark.parametrize(
    ("window", "problem"),
    [
        (dict(speed=0.0), "speed 0.0"),
        (dict(start_s=-1.0), "start >= 0"),
        (dict(start_s=3.0, end_s=2.0), "end after start"),
        (dict(channels="A("), "channels 'A\\('"),
    ],
)
def test_a_bad_window_is_refused_saying_what_is_wrong(window: dict, problem: str) -> None:
    with pytest.raises(LogReplayError, match=problem):
        ReplayWindow(**window)


def test_a_missing_or_foreign_file_is_refused_with_its_name(tmp_path: Path) -> None:
    with pytest.raises(LogReplayError, match="no log file"):
        open_log(tmp_path / "missing.lcmlog")
    junk = tmp_path / "junk.lcmlog"
    junk.write_bytes(b"not a log at all" * 10)
    with pytest.raises(LogReplayError, match="junk.lcmlog"):
        open_log(junk)
