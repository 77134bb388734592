"""The base of every dockable panel: a window with a fixed tag, built once, drawn every frame."""

from __future__ import annotations

import abc
from typing import Any, ClassVar

import dearpygui.dearpygui as dpg
from operator_ui.app.app_context import AppContext


class Panel(abc.ABC):
    """One dockable window.

    ``build`` makes its items (again after *Reset layout*), ``draw`` updates them from the
    replica and the inbox each frame, ``state`` reports what is shown for ``state.json``.
    Callbacks only call replica-side methods (through ``AppContext``) or set view state.

    Args:
        ui: the app context.
    """

    tag: ClassVar[int]
    title: ClassVar[str]
    draws_while_hidden: ClassVar[bool] = True
    """False: while the window is open but not visible (behind another tab of its dock, or
    collapsed), ``draw`` is skipped; the panel draws again on the frame it is shown, and
    before ``state``. Only for panels whose ``draw`` just shows (no sampling, no sending)."""

    def __init__(self, ui: AppContext) -> None:
        self.ui = ui

    def build(self) -> None:
        """Make the window and its items."""
        with dpg.window(label=f"{self.title}###{self.tag}", tag=self.tag):
            self.build_content()

    @abc.abstractmethod
    def build_content(self) -> None:
        """Make the items inside the window."""

    @abc.abstractmethod
    def draw(self) -> None:
        """Update the items from the replica and the latest messages."""

    def hidden(self) -> None:
        """Called instead of ``draw`` on each frame the window is closed."""

    def state(self) -> dict[str, Any]:
        """What the panel shows (panels add their content)."""
        return {}

    def shown(self) -> bool:
        """Whether the window is open (closed windows are skipped each frame)."""
        return bool(dpg.get_item_configuration(self.tag)["show"])

    def visible(self) -> bool:
        """Whether the window was drawn on the last frame (open, its tab in front)."""
        return bool(dpg.get_item_state(self.tag).get("visible"))
