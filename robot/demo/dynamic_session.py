"""The dynamic stack (sim, estimator, whole-body controller) and a behavior host in one process."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

import lcm
import pinocchio as pin

from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.sync.replica_loop import SYNC_RATE_HZ
from lcmtypes import controller_mode_t
from robot.control.wholebody.controller_process import ControllerProcess
from robot.control.wholebody.controller_session import ControllerSession
from robot.demo.robot_session import OperatorLink, RobotSession
from robot.estimation.estimator_process import EstimatorProcess
from robot.model.robot_description import load_robot_description
from robot.model.robot_frames import RobotFrames, from_state_message
from robot.sim.camera_renderer import CameraRenderer
from robot.sim.sim_process import SimProcess
from robot.sim.simulation import Simulation

# sim time the controller balances alone before the behavior host starts [s]
DEFAULT_SETTLE_S = 1.0
# lockstep wait of the sim for a joint command [s of wall time]; in one thread the answer is
# queued by the time the sim looks, so only a dropped state ever waits this long
COMMAND_TIMEOUT_S = 0.05
_MODE_NAMES = {
    controller_mode_t.WALKING: "WALKING",
    controller_mode_t.DAMPING: "DAMPING",
    controller_mode_t.STOP: "STOP",
}


class DynamicSession(RobotSession):
    """A tree hosted on the dynamic stack: sim, estimator, controller and host share ``memq://``.

    Each sim tick publishes SIM_SENSORS and waits for the JOINT_COMMAND of its utime; on one
    memq handle that wait dispatches, in this thread, the sensors to the estimator, its
    ROBOT_STATE to the controller (and to the host's clock and feedback) and the controller's
    joint command back to the sim, which then steps. A behavior tick runs every 500/30 sim
    ticks (every 1/30 s of sim time), so runs are repeatable and as fast as the host allows.
    Robot time is the ROBOT_STATE utime, as with the kinematic robot; ground truth is the sim's.

    Args:
        root: the tree to run.
        automatic: start with automatic execution on.
        world: the sim world (``flat``, ``door``, ``table``).
        seed: seeds the world's random draws.
        solver: the controller's QP solver, ``quadprog`` or ``osqp``.
        settle_s: sim time the controller balances alone before the host starts [s].
        world_params: parameters of the world (``robot.model.worlds``).
        camera_rate_hz: head camera captures per second of sim time; 0 renders none.
        renderer_factory: builds the camera renderer for the world's model.
        operator_link: bridge it to operators there (see ``RobotSession``).
    """

    kind = "dynamic"
    description = "the DYNAMIC stack (MuJoCo sim, state estimator, whole-body controller)"

    def __init__(
        self,
        root: NodeDefinition,
        automatic: bool = True,
        *,
        world: str = "flat",
        seed: int = 0,
        solver: str = "quadprog",
        settle_s: float = DEFAULT_SETTLE_S,
        world_params: Mapping[str, Any] | None = None,
        camera_rate_hz: float = 0.0,
        renderer_factory: Callable[[Any], CameraRenderer] | None = None,
        operator_link: OperatorLink | None = None,
    ) -> None:
        if not settle_s >= 0.0:
            raise ValueError(f"settle time must not be negative, got {settle_s} s")
        lc = lcm.LCM("memq://")
        description = load_robot_description()
        self.sim_process = SimProcess(
            lc,
            Simulation(world, seed, description=description, **dict(world_params or {})),
            command_timeout_s=COMMAND_TIMEOUT_S,
            camera_rate_hz=camera_rate_hz,
            renderer_factory=renderer_factory,
        )
        self.estimator_process = EstimatorProcess(lc, description)
        self.controller_process = ControllerProcess(lc, description, solver=solver)
        self._frames = RobotFrames(description)
        self._settle_ticks = max(1, math.ceil(settle_s / self.sim.timestep_s - 1e-9))
        self._syncs = 0
        self._sync_start_tick = 0
        super().__init__(lc, root, automatic, operator_link)

    @property
    def sim(self) -> Simulation:
        """The simulation: the ground truth of a run."""
        return self.sim_process.sim

    @property
    def controller(self) -> ControllerSession:
        """The controller's session (mode, reasons, refusals)."""
        return self.controller_process.session

    def true_frame_pose_in_world(self, name: str) -> pin.SE3:
        """A robot frame from the sim's true pelvis pose and joint positions (not the estimate)."""
        pelvis, joints = from_state_message(self.sim.ground_truth_message())
        return self._frames.poses_in_world(pelvis, self._frames.joint_array(joints))[name]

    @property
    def commands_rejected(self) -> int:
        """Commands the controller refused so far."""
        return self.controller.commands_rejected

    def diagnostics(self) -> list[str]:
        """The controller's mode when it is not walking, its refusals, and lockstep misses."""
        session = self.controller
        lines = []
        if session.mode != controller_mode_t.WALKING:
            lines.append(
                f"controller in {_MODE_NAMES.get(session.mode, session.mode)}: "
                f"{session.mode_reason}"
            )
        if session.commands_rejected:
            lines.append(
                f"controller refused {session.commands_rejected} commands; last: "
                f"{session.last_rejection}"
            )
        if self.sim_process.command_timeouts:
            lines.append(
                f"sim stepped {self.sim_process.command_timeouts} ticks without a joint command"
            )
        return lines

    def prime(self) -> None:
        """The controller balances alone for ``settle_s`` (one tick at least)."""
        self.sim_process.run_ticks(self._settle_ticks)
        self._sync_start_tick = self.sim.tick

    def advance_robot(self) -> None:
        """The sim ticks up to the next 1/30 s of sim time (16 or 17 at 2 ms)."""
        self._syncs += 1
        ticks_per_s = 1.0 / self.sim.timestep_s
        target = self._sync_start_tick + round(self._syncs * ticks_per_s / SYNC_RATE_HZ)
        while self.sim.tick < target:
            if not self.sim_process.tick():
                break
