"""The teleoperation panel: keyboard walking, armed by hand, only while execution is manual."""

from __future__ import annotations

import itertools
import math
from typing import Any

import dearpygui.dearpygui as dpg
from operator_ui.app import window_tags
from operator_ui.panels.panel import Panel
from operator_ui.teleop.keyboard_walk import (
    WalkDirection,
    plan_steps,
    teleop_refusal,
)

from lcmtypes import channels, footstep_list_t, footstep_t

KEYS = {
    dpg.mvKey_W: (1, 0, 0),
    dpg.mvKey_S: (-1, 0, 0),
    dpg.mvKey_A: (0, 1, 0),
    dpg.mvKey_D: (0, -1, 0),
    dpg.mvKey_Q: (0, 0, 1),
    dpg.mvKey_E: (0, 0, -1),
}
"""Held key -> (forward, left, turn)."""
HELP = "W/S forward/back, A/D sideways, Q/E turn; release to stop after the current step"


def yaw_of(w: float, x: float, y: float, z: float) -> float:
    """Heading of a (w, x, y, z) orientation [rad]."""
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def footstep_list(steps: list[Any], command_id: int, utime: int) -> footstep_list_t:
    """The controller's footstep message for planned steps (an empty list stops after the
    current step)."""
    message = footstep_list_t()
    message.utime, message.command_id = utime, command_id
    message.execution_mode = footstep_list_t.OVERRIDE
    message.swing_duration_s, message.swing_height_m = 0.7, 0.08
    message.transfer_duration_s, message.final_transfer_duration_s = 0.25, 0.5
    message.footsteps = []
    for index, step in enumerate(steps):
        footstep = footstep_t()
        footstep.footstep_id = command_id * 100 + index
        footstep.side = step.side
        footstep.sole_pose.position.x, footstep.sole_pose.position.y = step.x, step.y
        footstep.sole_pose.orientation.w = math.cos(step.yaw / 2)
        footstep.sole_pose.orientation.z = math.sin(step.yaw / 2)
        message.footsteps.append(footstep)
    message.num_footsteps = len(message.footsteps)
    return message


class TeleopPanel(Panel):
    """Keys held while this window is focused send a few footsteps toward their direction."""

    tag = window_tags.TELEOP
    title = "Teleop"

    def build_content(self) -> None:
        self._ids = itertools.count(1)
        self._walking = WalkDirection()
        self.sent: list[str] = []
        dpg.add_checkbox(label="Arm keyboard walking", tag="teleop-armed")
        dpg.add_text("", tag="teleop-status", wrap=400)
        dpg.add_text(HELP, wrap=400)

    def direction(self) -> WalkDirection:
        """What the held keys ask for (nothing unless this window has focus)."""
        if not dpg.is_item_focused(self.tag):
            return WalkDirection()
        forward = left = turn = 0
        for key, (f, sideways, t) in KEYS.items():
            if dpg.is_key_down(key):
                forward, left, turn = forward + f, left + sideways, turn + t
        return WalkDirection(max(-1, min(1, forward)), max(-1, min(1, left)), max(-1, min(1, turn)))

    def draw(self) -> None:
        state = self.ui.inbox.latest(channels.ROBOT_STATE)
        refusal = teleop_refusal(
            bool(dpg.get_value("teleop-armed")),
            self.ui.client.replica.control.automatic_execution,
            state is not None,
        )
        direction = self.direction() if not refusal else WalkDirection()
        if direction != self._walking:
            self._walking = direction
            self.walk(direction, state)
        dpg.set_value(
            "teleop-status",
            refusal or ("walking" if not direction.idle else "armed: hold a key to walk"),
        )

    def walk(self, direction: WalkDirection, state: Any) -> None:
        """Send the steps for a direction (an empty list for none: stop after this step)."""
        steps = []
        if not direction.idle:
            pelvis = state.pelvis_pose
            yaw = yaw_of(
                pelvis.orientation.w,
                pelvis.orientation.x,
                pelvis.orientation.y,
                pelvis.orientation.z,
            )
            first_side = 0 if direction.left >= 0 and direction.turn >= 0 else 1
            steps = plan_steps(pelvis.position.x, pelvis.position.y, yaw, direction, first_side)
        message = footstep_list(steps, next(self._ids), state.utime if state else 0)
        self.ui.client.link.send(channels.CONTROLLER_FOOTSTEPS, message)
        self.sent.append(f"{len(steps)} footsteps {tuple(direction)}")

    def state(self) -> dict[str, Any]:
        return {
            "armed": dpg.get_value("teleop-armed"),
            "status": dpg.get_value("teleop-status"),
            "sent": self.sent[-10:],
        }
