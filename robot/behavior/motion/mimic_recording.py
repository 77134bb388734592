"""Recorded whole-body motion for Mimic: joint positions and the pelvis relative to the mid-feet."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin

from behaviors.io.behavior_file_saver import write_atomically

FORMAT = "mimic-recording-1"


@dataclass(frozen=True)
class MimicRecording:
    """A whole-body motion, replayable from any stance.

    Pelvis poses are relative to the mid-feet frame at the start of the recording, so a replay
    can be aligned to wherever the robot stands.

    Attributes:
        joint_names: the joints recorded, in column order.
        times_s: sample times from the start, increasing [s].
        positions_rad: one row of joint positions per sample [rad].
        pelvis_in_mid_feet: the pelvis frame per sample, in the starting mid-feet frame.
    """

    joint_names: tuple[str, ...]
    times_s: tuple[float, ...]
    positions_rad: tuple[tuple[float, ...], ...]
    pelvis_in_mid_feet: tuple[pin.SE3, ...]

    def __post_init__(self) -> None:
        count = len(self.times_s)
        if count < 2:
            raise ValueError("a recording needs at least two samples")
        if any(b <= a for a, b in zip(self.times_s, self.times_s[1:])) or self.times_s[0] < 0:
            raise ValueError("recording times must start at 0 or later and increase")
        if len(self.positions_rad) != count or len(self.pelvis_in_mid_feet) != count:
            raise ValueError("a recording needs one joint row and one pelvis pose per sample")
        if any(len(row) != len(self.joint_names) for row in self.positions_rad):
            raise ValueError(f"every joint row needs {len(self.joint_names)} values")
        values = [value for row in self.positions_rad for value in row] + list(self.times_s)
        if not all(math.isfinite(value) for value in values):
            raise ValueError("a recording has a NaN or infinite value")

    def save(self, path: Path) -> None:
        """Write the recording as JSON, atomically."""
        poses = []
        for pose in self.pelvis_in_mid_feet:
            quaternion = pin.Quaternion(pose.rotation)
            poses.append(
                [
                    *(round(float(v), 6) for v in pose.translation),
                    *(
                        round(float(v), 6)
                        for v in (quaternion.w, quaternion.x, quaternion.y, quaternion.z)
                    ),
                ]
            )
        text = (
            json.dumps(
                {
                    "format": FORMAT,
                    "jointNames": list(self.joint_names),
                    "timeS": [round(t, 4) for t in self.times_s],
                    "positions": [[round(v, 6) for v in row] for row in self.positions_rad],
                    "pelvisInMidFeet": poses,
                }
            )
            + "\n"
        )
        write_atomically(path, text)

    @classmethod
    def load(cls, path: Path) -> MimicRecording:
        """Read a recording; a bad file raises ValueError naming the file and the problem."""
        try:
            raw = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError) as error:
            raise ValueError(f"cannot read mimic recording {path}: {error}") from None
        if not isinstance(raw, dict) or raw.get("format") != FORMAT:
            raise ValueError(f"{path} is not a {FORMAT} file")
        try:
            poses = []
            for x, y, z, qw, qx, qy, qz in raw["pelvisInMidFeet"]:
                quaternion = pin.Quaternion(qw, qx, qy, qz)
                quaternion.normalize()
                poses.append(pin.SE3(quaternion.matrix(), np.array([x, y, z], dtype=float)))
            return cls(
                tuple(raw["jointNames"]),
                tuple(float(t) for t in raw["timeS"]),
                tuple(tuple(float(v) for v in row) for row in raw["positions"]),
                tuple(poses),
            )
        except (KeyError, TypeError, ValueError) as error:
            raise ValueError(f"bad mimic recording {path}: {error}") from None


class MimicRecorder:
    """Collects robot states into a recording: call ``add`` per state, then ``recording``."""

    def __init__(self) -> None:
        self.joint_names: tuple[str, ...] = ()
        self._samples: list[tuple[float, tuple[float, ...], pin.SE3]] = []
        self._start: tuple[float, pin.SE3] | None = None

    def add(
        self,
        time_s: float,
        joint_positions: dict[str, float],
        pelvis_in_world: pin.SE3,
        mid_feet_in_world: pin.SE3,
    ) -> None:
        """Record one sample; the first one's mid-feet frame anchors the whole recording."""
        if self._start is None:
            self._start = (time_s, mid_feet_in_world.copy())
            self.joint_names = tuple(joint_positions)
        start_s, anchor = self._start
        if self._samples and time_s <= self._samples[-1][0] + start_s:
            return  # a repeated or older state
        row = tuple(float(joint_positions[name]) for name in self.joint_names)
        self._samples.append((time_s - start_s, row, anchor.actInv(pelvis_in_world)))

    def recording(self) -> MimicRecording:
        """The samples so far as a recording."""
        return MimicRecording(
            self.joint_names,
            tuple(s[0] for s in self._samples),
            tuple(s[1] for s in self._samples),
            tuple(s[2] for s in self._samples),
        )
