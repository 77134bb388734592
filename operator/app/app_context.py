"""What every panel reads and calls: the replica client, the editor, the inbox, the view."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from operator_ui.app.message_inbox import MessageInbox
from operator_ui.app.view_state import ViewState
from operator_ui.client.behavior_client import BehaviorClient
from operator_ui.editing.pending_edits import FieldKey, PendingEdits
from operator_ui.editing.tree_editor import TreeEditor

from behaviors.errors import StackError
from behaviors.fields.last_modified import LastModified
from behaviors.io.behavior_library import BehaviorLibrary
from behaviors.nodes.base.node_state import NodeState
from robot.model.robot_description import FRAMES

WORLD_FRAME = "World"


@dataclass
class AppContext:
    """The app's shared objects; panels draw from them and their callbacks call into them.

    Attributes:
        client: the operator replica (tree, scene, link, loop).
        editor: every tree edit, undoable.
        pending: edits not yet shown by the robot, and edits that lost a race.
        inbox: the latest messages of the other channels.
        view: selection and other view-only state.
        library: where behavior files are loaded from and saved to.
        monotonic: the local clock [s].
        replay: while the timeline shows a log, the log's messages at its time (read like the
            inbox); None shows the live inbox.
    """

    client: BehaviorClient
    editor: TreeEditor
    pending: PendingEdits
    inbox: MessageInbox
    view: ViewState
    library: BehaviorLibrary
    monotonic: Callable[[], float]
    replay: Any = None

    @classmethod
    def create(
        cls,
        client: BehaviorClient,
        inbox: MessageInbox,
        library: BehaviorLibrary,
        monotonic: Callable[[], float],
    ) -> AppContext:
        """Wire the editor and the pending-edit tracker to a client."""
        pending = PendingEdits(client.replica.id, lambda key: robot_record(client, key))
        client.robot_changed.append(pending.clear)
        return cls(
            client, TreeEditor(client.replica), pending, inbox, ViewState(), library, monotonic
        )

    def messages(self) -> Any:
        """What the camera, twin and plots panels draw: the timeline's log at its time while
        one is shown, else the live inbox (both answer ``latest``, ``age_s``, ``history``,
        ``heartbeats`` and ``monotonic``)."""
        return self.inbox if self.replay is None else self.replay

    def selected(self) -> NodeState | None:
        """The selected node, if it is still in the tree."""
        tree = self.client.replica.tree
        if tree is None or self.view.selected_id not in tree:
            return None
        return tree.node(self.view.selected_id)

    def frame_names(self) -> list[str]:
        """Frames a pose can be given in: world, the robot's frames, the scene's objects."""
        return [WORLD_FRAME, *FRAMES, *sorted(self.client.scene.objects)]

    def writer_name(self, writer_id: int) -> str:
        """Who a writer id is, as a person reads it."""
        replica = self.client.replica
        if writer_id == 0:
            return "nobody (the file's value)"
        if writer_id == replica.id:
            return "this operator"
        if writer_id == replica.robot_id:
            return "the robot"
        return f"operator {writer_id:016x}"

    def act(self, action: Callable[[], Any], done: str = "") -> None:
        """Run an operator action; a refused one is reported and changes nothing else."""
        try:
            action()
        except StackError as error:
            self.view.say(str(error), is_error=True)
            return
        if done:
            self.view.say(done)

    def write_field(self, node_id: int, json_name: str, value: Any) -> None:
        """Write a definition field (node id 0: an execution field) and track it until confirmed."""
        replica = self.client.replica
        holder = replica.control if node_id == 0 else replica.node(node_id).definition
        if holder.values()[json_name] == value:
            return  # nothing to send: a rewrite of the same value would never be confirmed
        if node_id == 0:
            self.editor.set_execution(json_name, value)
            record = replica.control.modified(json_name)
        else:
            self.editor.set_field(node_id, json_name, value)
            record = replica.node(node_id).definition.modified(json_name)
        self.pending.wrote(FieldKey(node_id, json_name), record)


def robot_record(client: BehaviorClient, key: FieldKey) -> LastModified:
    """The robot's last-modified record of a field, as this operator last received it."""
    if key.node_id == 0:
        snapshot = client.robot_snapshot
        if snapshot is None or key.json_name not in snapshot.execution:
            return LastModified()
        return snapshot.execution[key.json_name][1]
    payload = client.robot_payloads.get(key.node_id)
    return LastModified() if payload is None else payload.definition.modified(key.json_name)
