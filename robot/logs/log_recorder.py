"""Records LCM traffic with LCM's own logger and keeps the log's sidecar up to date."""

from __future__ import annotations

import logging
import signal
import subprocess
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from behaviors.fields.replica_role import ReplicaRole
from behaviors.sync.tree_message_sender import peek_sender
from lcmtypes import channels
from lcmtypes.guarded_edge import GuardedEdge
from lcmtypes.heartbeat_publisher import HeartbeatPublisher
from robot.logs.log_sidecar import LogSidecar, SeenProcess
from robot.process.child_process import die_with_parent

LOG = logging.getLogger(__name__)
SIDECAR_EVERY_S = 1.0
LOOP_RATE_HZ = 10.0
STOP_TIMEOUT_S = 4.0


class LogRecorder:
    """Runs the real ``lcm-logger`` binary on a file and writes ``FILE.json`` beside it.

    The binary (not the venv's Python wrapper, which loses the last messages when interrupted)
    writes a standard LCM event log; on stop it gets SIGINT and flushes everything. Meanwhile
    this object listens to HEARTBEAT and BEHAVIOR_TREE for the sidecar: processes seen and the
    robot replicas' ids. The sidecar is rewritten each second, so a killed recorder still leaves
    one.

    Args:
        lc: the LCM handle to listen on (the same URL the logger records).
        logger_binary: path of LCM's ``lcm-logger``.
        log_path: the event log to write.
        sidecar: the sidecar to fill (start time, revision, channels, URL already set).
        wall_clock: wall time [s since the epoch].
    """

    def __init__(
        self,
        lc: Any,
        logger_binary: Path,
        log_path: Path,
        sidecar: LogSidecar,
        wall_clock: Callable[[], float] = time.time,
    ) -> None:
        self.lc = GuardedEdge.of(lc)
        self.logger_binary = logger_binary
        self.log_path = log_path
        self.sidecar = sidecar
        self.sidecar_path = LogSidecar.path_for(log_path)
        self.wall_clock = wall_clock
        self._seen: set[tuple[str, str, int]] = set()
        self._stopping = False
        self._logger: subprocess.Popen[bytes] | None = None
        self.heartbeat = HeartbeatPublisher(self.lc, "record", LOOP_RATE_HZ)
        self._subscriptions = [
            self.lc.subscribe(channels.HEARTBEAT, self._on_heartbeat),
            # only the sender is read, without decoding the whole tree
            self.lc.subscribe(channels.BEHAVIOR_TREE, self._on_tree, decode=_tree_sender),
        ]

    @property
    def undecodable(self) -> int:
        """Heartbeats and tree messages the recorder could not read (they are logged anyway)."""
        return self.lc.rejections.total

    def stop(self) -> None:
        """Ask the loop in ``run`` to finish (safe from a signal handler)."""
        self._stopping = True

    def run(self, duration_s: float | None = None) -> int:
        """Record until ``stop`` or the duration; returns the logger's exit status."""
        self._logger = subprocess.Popen(
            [
                str(self.logger_binary),
                "--quiet",
                "--force",
                f"--channel={self.sidecar.channels}",
                f"--lcm-url={self.sidecar.lcm_url}",
                str(self.log_path),
            ],
            preexec_fn=die_with_parent,
            start_new_session=True,  # Ctrl-C reaches it once, from stop(), not twice
        )
        self.sidecar.write(self.sidecar_path)
        end_s = None if duration_s is None else time.monotonic() + duration_s
        next_write_s = time.monotonic() + SIDECAR_EVERY_S
        try:
            while not self._stopping and self._logger.poll() is None:
                if end_s is not None and time.monotonic() >= end_s:
                    break
                try:
                    self.lc.handle_timeout(round(1000 / LOOP_RATE_HZ))
                except OSError:
                    continue  # a signal interrupted the wait
                self.heartbeat.iteration(time.monotonic(), round(self.wall_clock() * 1e6))
                if time.monotonic() >= next_write_s:
                    self.sidecar.write(self.sidecar_path)
                    next_write_s += SIDECAR_EVERY_S
        finally:
            status = self._stop_logger()
            self.sidecar.stopped_s = self.wall_clock()
            self.sidecar.write(self.sidecar_path)
            for subscription in self._subscriptions:
                self.lc.unsubscribe(subscription)
        return status

    def _stop_logger(self) -> int:
        logger = self._logger
        assert logger is not None
        if logger.poll() is None:
            logger.send_signal(signal.SIGINT)
            try:
                logger.wait(STOP_TIMEOUT_S)
            except subprocess.TimeoutExpired:
                LOG.error("lcm-logger did not stop on SIGINT; killing it")
                logger.kill()
                logger.wait()
        # lcm-logger ends with SIGINT's status when asked to stop: that is success
        return 0 if logger.returncode in (0, -signal.SIGINT) else logger.returncode

    def _on_heartbeat(self, channel: str, message: Any) -> None:
        key = (message.process_name, message.hostname, message.pid)
        if key not in self._seen:
            self._seen.add(key)
            self.sidecar.processes.append(SeenProcess(*key, first_heard_s=self.wall_clock()))

    def _on_tree(self, channel: str, sender: tuple[int, ReplicaRole]) -> None:
        sender_id, role = sender
        if role is ReplicaRole.ROBOT and sender_id not in self.sidecar.robot_ids:
            self.sidecar.robot_ids.append(sender_id)


def _tree_sender(data: bytes) -> tuple[int, ReplicaRole]:
    sender = peek_sender(data)
    if sender is None:
        raise ValueError("not a behavior_tree_t message: no sender to read")
    return sender
