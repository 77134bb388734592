"""What the operator is looking at: selection, collapsed rows, the last message. Not the tree."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class ViewState:
    """View-only state of the app; the tree itself is always read from the replica.

    Attributes:
        selected_id: the selected node's id, 0 for none.
        collapsed: ids of rows whose children are hidden.
        message: the latest result or error of an operator action, shown in the menu bar.
        message_is_error: whether ``message`` reports a failure.
        insert_where: where the node library inserts: before, after or inside the selection.
        library_open: whether the node library dialog is open.
        reset_layout_requested: the UI is rebuilt with the default layout after this frame.
        quit_requested: the app stops after this frame.
    """

    selected_id: int = 0
    collapsed: set[int] = field(default_factory=set)
    message: str = ""
    message_is_error: bool = False
    insert_where: str = "after"
    library_open: bool = False
    reset_layout_requested: bool = False
    quit_requested: bool = False

    def say(self, message: str, is_error: bool = False) -> None:
        """Show the outcome of an action."""
        self.message, self.message_is_error = message, is_error
