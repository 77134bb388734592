"""The small JSON file beside an LCM event log: when, which revision, processes and robot."""

from __future__ import annotations

import json
import os
import tempfile
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from behaviors.errors import StackError


class LogSidecarError(StackError):
    """A sidecar file cannot be read."""


@dataclass(frozen=True)
class SeenProcess:
    """A process whose heartbeat the recorder heard.

    Attributes:
        name: its process name (``sim``, ``behavior``, ...).
        hostname: the host it runs on.
        pid: its process id on that host.
        first_heard_s: wall time of its first heartbeat in the log [s since the epoch].
    """

    name: str
    hostname: str
    pid: int
    first_heard_s: float


@dataclass
class LogSidecar:
    """What a log file cannot say about itself.

    Attributes:
        log_file: the event log's file name (no directory).
        started_s: wall time the recording started [s since the epoch].
        stopped_s: wall time it stopped, None while recording.
        git_revision: the project's revision (``-dirty`` when the work tree had changes).
        channels: the channel regular expression recorded.
        lcm_url: the LCM URL recorded from.
        robot_ids: the id of every robot replica heard on BEHAVIOR_TREE (a restarted behavior
            process has a new one), in the order first heard.
        processes: every process heard on HEARTBEAT, in the order first heard.
    """

    log_file: str
    started_s: float
    git_revision: str
    channels: str
    lcm_url: str
    stopped_s: float | None = None
    robot_ids: list[int] = field(default_factory=list)
    processes: list[SeenProcess] = field(default_factory=list)

    @staticmethod
    def path_for(log_path: Path) -> Path:
        """Where the sidecar of a log lives: ``run.lcmlog`` -> ``run.lcmlog.json``."""
        return log_path.with_name(log_path.name + ".json")

    def to_json(self) -> dict[str, Any]:
        """The JSON object (key order fixed)."""
        return asdict(self)

    def write(self, path: Path) -> None:
        """Write atomically (temp file, then rename), so a reader never sees half a file."""
        text = json.dumps(self.to_json(), indent=2) + "\n"
        handle, temp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
        try:
            with os.fdopen(handle, "w") as stream:
                stream.write(text)
            os.chmod(temp, 0o644)  # mkstemp makes it private; a log's sidecar is not
            os.replace(temp, path)
        except BaseException:
            os.unlink(temp)
            raise

    @classmethod
    def read(cls, path: Path) -> LogSidecar:
        """Read a sidecar; LogSidecarError names the file and the problem."""
        try:
            data = json.loads(path.read_text())
            processes = [SeenProcess(**process) for process in data.pop("processes", [])]
            return cls(**data, processes=processes)
        except (OSError, ValueError, TypeError) as error:
            raise LogSidecarError(f"{path}: not a log sidecar ({error})") from None
