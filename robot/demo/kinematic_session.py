"""The kinematic robot and a behavior host in one process, ticked in lockstep robot time."""

from __future__ import annotations

import lcm
import pinocchio as pin

from behaviors.nodes.base.node_definition import NodeDefinition
from robot.demo.robot_session import OperatorLink, RobotSession
from robot.kinematic.kinematic_robot import KinematicRobot
from robot.kinematic.kinematic_robot_process import KinematicRobotProcess

ROBOT_RATE_HZ = 250
SYNC_RATE_HZ = 30


class KinematicSession(RobotSession):
    """A tree hosted on the kinematic robot: both share an in-process LCM (``memq://``).

    Each ``step`` runs 250/30 robot ticks, then one behavior tick, so runs are repeatable and
    as fast as the host allows. The robot moves exactly as commanded: no dynamics, no estimator.

    Args:
        root: the tree to run.
        automatic: start with automatic execution on.
        operator_link: bridge it to operators there (see ``RobotSession``).
    """

    kind = "kinematic"
    description = "the KINEMATIC robot (no dynamics; it moves exactly as commanded)"

    def __init__(
        self,
        root: NodeDefinition,
        automatic: bool = True,
        operator_link: OperatorLink | None = None,
    ) -> None:
        lc = lcm.LCM("memq://")
        self.robot_process = KinematicRobotProcess(lc, rate_hz=ROBOT_RATE_HZ)
        self._ticks_per_sync = ROBOT_RATE_HZ // SYNC_RATE_HZ
        super().__init__(lc, root, automatic, operator_link)

    @property
    def robot(self) -> KinematicRobot:
        """The kinematic robot (its state is the ground truth of a run)."""
        return self.robot_process.robot

    def true_frame_pose_in_world(self, name: str) -> pin.SE3:
        """A robot frame of the kinematic robot: what it commands is where it is."""
        return self.robot.frame_pose_in_world(name)

    @property
    def commands_rejected(self) -> int:
        """Commands the kinematic robot refused so far."""
        return self.robot.rejected_count

    def diagnostics(self) -> list[str]:
        """The robot's refusals, when there were any."""
        rejections = self.robot.controller_status_message()
        if not rejections.commands_rejected:
            return []
        return [
            f"the robot refused {rejections.commands_rejected} commands; last: "
            f"{rejections.last_rejection}"
        ]

    def prime(self) -> None:
        """One robot tick: the first ROBOT_STATE."""
        self.robot_process.tick()

    def advance_robot(self) -> None:
        """250/30 robot ticks, each answering the commands that arrived before it."""
        for _ in range(self._ticks_per_sync):
            self.robot_process.tick()
            self.robot_process.handle_pending()
