"""The controller command API shared by the whole-body controller and the kinematic robot.

Both take the same CONTROLLER_* messages: the checks of their fields, the trajectories they
become, the pose conversions and the names of the tasks they report live here once. So does the
flat-ground footstep planner that fills a footstep list from a walk's goals
(``footstep_planner``, ``walk_plan``): the walk executor sends its plan, and the operator app
previews the same plan, so the operator may import it (DESIGN §3).
"""

from __future__ import annotations

from robot.command_api.command_errors import CommandRejectedError, MalformedMessageError
from robot.command_api.task_names import TASK_NAMES

__all__ = ["TASK_NAMES", "CommandRejectedError", "MalformedMessageError"]
