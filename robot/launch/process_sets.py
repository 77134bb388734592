"""The named sets ``bin/launch`` starts: sim, kinematic, operator."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from behaviors.errors import StackError
from behaviors.link.operator_key import OperatorKeyError, default_key_path, load_key
from lcmtypes import channels
from robot.launch.process_spec import ProcessSpec

REPOSITORY = Path(__file__).resolve().parents[2]
SET_NAMES = ("sim", "kinematic", "operator")
DEFAULT_TREE = "door/DoorTraversal.json"


class LaunchError(StackError):
    """A launch set cannot be built as asked."""


@dataclass(frozen=True)
class LaunchOptions:
    """What ``bin/launch`` passes through to the processes.

    Attributes:
        world: the sim's world (``flat``, ``door``, ``table``); None: the sim's default.
        seed: the sim's random seed; None: the sim's default.
        tree: the behavior to host (a library name or a path).
        record: an event log to record the run to; None: no recording.
    """

    world: str | None = None
    seed: int | None = None
    tree: str = DEFAULT_TREE
    record: Path | None = None


def process_set(
    name: str, options: LaunchOptions, repository: Path = REPOSITORY
) -> tuple[list[ProcessSpec], list[str]]:
    """The processes of a named set, and notes on what the set leaves out and why.

    Raises:
        LaunchError: unknown set, an option the set does not take, or a missing entry point.
    """
    bin_dir = repository / "bin"

    def command(script: str, *args: str) -> tuple[str, ...]:
        return (str(bin_dir / script), *args)

    notes: list[str] = []
    specs: list[ProcessSpec] = []
    if name not in SET_NAMES:
        raise LaunchError(f"unknown set '{name}'; sets: {', '.join(SET_NAMES)}")
    if name != "sim" and (options.world is not None or options.seed is not None):
        raise LaunchError(f"--world and --seed are for the sim set, not '{name}'")
    behavior = ProcessSpec("behavior", command("behavior", options.tree))
    perception_script = bin_dir / "perception"
    if name == "sim":
        sim_args: list[str] = []
        if options.world is not None:
            sim_args += ["--world", options.world]
        if options.seed is not None:
            sim_args += ["--seed", str(options.seed)]
        specs += [
            ProcessSpec("controller", command("controller"), f"-> {channels.JOINT_COMMAND}"),
            ProcessSpec("estimator", command("estimator"), f"-> {channels.ROBOT_STATE}"),
            ProcessSpec("sim", command("sim", *sim_args), after=("controller", "estimator")),
        ]
        if perception_script.exists():
            specs.append(ProcessSpec("perception", command("perception")))
        else:
            notes.append("perception left out: there is no bin/perception in this checkout")
        specs.append(behavior)
    elif name == "kinematic":
        specs.append(ProcessSpec("kinematic-robot", command("kinematic-robot")))
        notes.append("perception left out: the kinematic robot renders no camera images")
        specs.append(behavior)
    else:
        if not (bin_dir / "operator").exists():
            raise LaunchError("the operator set needs bin/operator, which this checkout lacks")
        specs.append(ProcessSpec("operator", command("operator")))
        try:
            load_key(default_key_path())
        except OperatorKeyError as error:
            notes.append(f"the operator app runs UNKEYED and the robot will refuse it: {error}")
    if options.record is not None:
        if options.record.exists():
            raise LaunchError(f"--record {options.record}: the file exists; choose a new name")
        specs.append(
            ProcessSpec("record", command("record", str(options.record)), stop_last=True)
        )
    return specs, notes
