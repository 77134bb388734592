"""The ``behavior`` scenario: a library tree run in-process on the dynamic or kinematic robot."""

from __future__ import annotations

import functools
import math
import time
from collections.abc import Mapping
from types import MappingProxyType

from behaviors.io.behavior_file_loader import BehaviorFileLoader
from behaviors.io.behavior_library import BehaviorLibrary
from behaviors.io.load_problem import BehaviorFileError
from lcmtypes import controller_mode_t
from robot.demo.behavior_demo import SessionFactory, run_behavior
from robot.demo.dynamic_session import DEFAULT_SETTLE_S, DynamicSession
from robot.demo.kinematic_session import KinematicSession
from robot.demo.robot_session import RobotSession
from robot.scenario.scenario_definition import ScenarioDefinition, StringParameter
from robot.scenario.scenario_errors import ScenarioError, ScenarioParameterError
from robot.scenario.scenario_runner import ScenarioResult

BEHAVIOR_STACK = "behavior"
DEFAULT_TREE = "look/LookAround.json"
_FLAGS = ("kinematic", "osqp")


def library_trees() -> list[str]:
    """The library names of the behavior library's trees, sorted."""
    return BehaviorLibrary().files()


def _check(params: Mapping[str, float]) -> None:
    for flag in _FLAGS:
        if params[flag] not in (0.0, 1.0):
            raise ScenarioParameterError(
                f"parameter {flag!r} of scenario 'behavior' must be 0 or 1, got {params[flag]:g}"
            )
    if params["settle_s"] < 0.0:
        raise ScenarioParameterError(
            f"parameter 'settle_s' of scenario 'behavior' must not be negative, got "
            f"{params['settle_s']:g}"
        )


BEHAVIOR_SCENARIO = ScenarioDefinition(
    name="behavior",
    description="a behavior library tree on the dynamic stack (or the kinematic robot), "
    "in one process",
    defaults=MappingProxyType(
        {
            "duration_s": 120.0,
            "min_pelvis_height_m": 0.6,
            "kinematic": 0.0,
            "osqp": 0.0,
            "settle_s": DEFAULT_SETTLE_S,
        }
    ),
    stack=BEHAVIOR_STACK,
    help=MappingProxyType(
        {
            "tree": "the behavior to run",
            "duration_s": "robot time the behavior may take before it counts as failed [s]",
            "min_pelvis_height_m": "a true pelvis below this height means the robot fell [m]",
            "kinematic": "1 runs on the kinematic robot instead of the dynamic stack",
            "osqp": "1 runs the controller with OSQP instead of quadprog (dynamic stack)",
            "settle_s": "sim time the controller balances before the behavior starts "
            "(dynamic stack) [s]",
        }
    ),
    strings=MappingProxyType(
        {"tree": StringParameter(DEFAULT_TREE, library_trees, "a tree of the behavior library")}
    ),
    check=_check,
)


class BehaviorScenario:
    """Runs one library tree with automatic execution in a ``RobotSession`` and judges it.

    The tree, the robot and the behavior host share one in-process LCM and tick in lockstep
    (``DynamicSession``, or ``KinematicSession`` with ``kinematic=1``), so no processes start.
    It succeeds when every leaf ran with no failure stopping execution, within ``duration_s``
    of robot time, without the true pelvis dropping below ``min_pelvis_height_m`` and without
    the controller leaving WALKING. The metrics say how long it took and how fast it ran.

    Args:
        definition: the scenario (``BEHAVIOR_SCENARIO``).
        params: its checked numeric parameters.
        strings: its checked string parameters (``tree``).
        seed: seeds the sim world's random draws.
    """

    def __init__(
        self,
        definition: ScenarioDefinition,
        params: Mapping[str, float],
        strings: Mapping[str, str],
        *,
        seed: int = 0,
    ) -> None:
        self.definition = definition
        self.params = dict(params)
        self.tree = strings["tree"]
        self.seed = seed
        self.kinematic = bool(self.params["kinematic"])
        self.session: RobotSession | None = None
        self.pelvis_height_min_m = math.inf

    def _session_factory(self) -> SessionFactory:
        if self.kinematic:
            return KinematicSession
        return functools.partial(
            DynamicSession,
            seed=self.seed,
            solver="osqp" if self.params["osqp"] else "quadprog",
            settle_s=self.params["settle_s"],
        )

    def _watch(self, session: RobotSession) -> None:
        self.session = session
        height_m = float(session.true_frame_pose_in_world("Pelvis").translation[2])
        self.pelvis_height_min_m = min(self.pelvis_height_min_m, height_m)

    def run(self) -> ScenarioResult:
        """Runs the tree to its end, a failure or ``duration_s``; the result says which.

        Raises:
            ScenarioError: the tree does not load.
        """
        start_s = time.monotonic()
        try:
            root = BehaviorFileLoader(BehaviorLibrary()).load(self.tree).root
        except BehaviorFileError as error:
            raise ScenarioError(f"behavior {self.tree!r} does not load: {error}") from None
        run = run_behavior(
            root,
            limit_s=self.params["duration_s"],
            echo=False,
            session_factory=self._session_factory(),
            watch=self._watch,
        )
        session = self.session
        fell = self.pelvis_height_min_m < self.params["min_pelvis_height_m"]
        metrics = {
            "robot_time_s": run.robot_time_s,
            "real_time_factor": run.real_time_factor,
            "setup_wall_time_s": run.setup_time_s,
            "leaves": float(run.leaves),
            "leaf_starts": float(run.started),
            "leaves_failed": float(len(run.failures)),
            "pelvis_height_min_m": self.pelvis_height_min_m,
            "commands_rejected": float(session.commands_rejected if session else 0),
        }
        failures = list(run.failures)
        if run.timed_out:
            failures.append(f"not finished after {self.params['duration_s']:g} s of robot time")
        failures += [f"{run.robot} robot: {line}" for line in run.diagnostics]
        stopped = ""
        if isinstance(session, DynamicSession):
            damping = session.controller.mode != controller_mode_t.WALKING
            metrics["controller_damping"] = float(damping)
            metrics["sim_command_timeouts"] = float(session.sim_process.command_timeouts)
            if damping:
                stopped = f"the controller left WALKING: {session.controller.mode_reason}"
        return ScenarioResult(
            scenario=self.definition.name,
            params={"tree": self.tree, **self.params},
            success=run.succeeded and not fell and not stopped,
            fell=fell,
            metrics=metrics,
            robot_time_s=run.robot_time_s,
            wall_time_s=time.monotonic() - start_s,
            error=stopped,
            failures=failures,
        )
