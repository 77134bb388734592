"""Executor of the DoorTraversal node type."""

from __future__ import annotations

from behaviors.nodes.base.node_state import NodeState
from behaviors.nodes.scene.door_traversal_state import DoorTraversalState
from robot.behavior.execution_context import ExecutionContext
from robot.behavior.node_executor import NodeExecutor

ENTRY_CHECKPOINTS = {"AJAR": "Ajar", "OPEN": "Open"}


class DoorTraversalExecutor(NodeExecutor[DoorTraversalState]):
    """Chooses the branch for the door the scene holds, and where in it to start.

    Every tick it reads the door frame object (``doorFrameObjectName``) from the behavior scene.
    Once the object is established with a door type, the branch child named by the matching
    branch field is the only active one (execution skips the other three), and the opening
    state follows from its angle: closed below ``ajarAngleInDegrees``, open from
    ``openAngleInDegrees``, ajar between. Entering the branch, an ajar or open door starts at the
    branch's checkpoint named Ajar or Open. Until the door type is known, no leaf in or after
    the branches may start: the first to try fails, saying why. Each change of what the
    traversal makes of the door (type, opening state, branch) goes into its node log, so an
    operator sees what the robot perceived and what it chose.
    """

    def __init__(self, state: DoorTraversalState) -> None:
        super().__init__(state)
        self._logged_reading = ("UNKNOWN", "UNKNOWN", "")

    def _branches(self) -> dict[str, NodeState]:
        definition = self.state.definition
        names = {
            "LEFT_PUSH": definition.left_push_branch,
            "LEFT_PULL": definition.left_pull_branch,
            "RIGHT_PUSH": definition.right_push_branch,
            "RIGHT_PULL": definition.right_pull_branch,
        }
        by_name = {child.name: child for child in self.state.children}
        return {kind: by_name[name] for kind, name in names.items() if name in by_name}

    def update(self, context: ExecutionContext) -> None:
        self._choose(context)
        # what a tick ends with is logged, not what a leaf's scene edit left for a moment
        reading = self._reading()
        if reading != self._logged_reading:
            self._logged_reading = reading
            self.state.log("INFO", self._describe(), context.now_s)

    def _reading(self) -> tuple[str, str, str]:
        state = self.state
        return (str(state.door_type), str(state.door_opening_state), str(state.chosen_branch))

    def _describe(self) -> str:
        door_type, opening, branch = self._reading()
        name = self.state.definition.door_frame_object_name
        if door_type == "UNKNOWN":
            return f"door type not known: no established '{name}' with a door type in the scene"
        hinge, _, way = door_type.partition("_")
        taking = f"taking branch '{branch}'" if branch else "no branch of the traversal is for it"
        return f"perceived '{name}': {hinge} hinge, {way}, {opening.lower()}; {taking}"

    def _choose(self, context: ExecutionContext) -> None:
        definition = self.state.definition
        scene = context.scene
        door = scene.objects.get(str(definition.door_frame_object_name)) if scene else None
        if door is None or not door.is_established or door.door_type == "UNKNOWN":
            self.state.door_type = "UNKNOWN"
            self.state.door_opening_state = "UNKNOWN"
            self.state.chosen_branch = ""
            for branch in self._branches().values():
                branch.is_active = True
            return
        angle_deg = abs(float(door.open_angle_in_degrees))
        if angle_deg < definition.ajar_angle_in_degrees:
            opening = "CLOSED"
        elif angle_deg < definition.open_angle_in_degrees:
            opening = "AJAR"
        else:
            opening = "OPEN"
        self.state.door_type = str(door.door_type)
        self.state.door_opening_state = opening
        branches = self._branches()
        chosen = branches.get(str(door.door_type))
        self.state.chosen_branch = chosen.name if chosen is not None else ""
        for branch in branches.values():
            branch.is_active = branch is chosen

    def entry(self, leaf: NodeState, context: ExecutionContext) -> NodeState | None:
        # the scene may have changed since this tick's update: a scene action that ran in it
        # may just have put the door frame there
        self._choose(context)
        chosen = self._branches().get(str(self.state.door_type))
        checkpoint = ENTRY_CHECKPOINTS.get(str(self.state.door_opening_state))
        if chosen is None or checkpoint is None or leaf is not _first_leaf(chosen):
            return None
        return next((node for node in chosen.walk() if node.name == checkpoint), None)

    def veto(self, leaf: NodeState, context: ExecutionContext) -> str | None:
        self._choose(context)
        branches = list(self._branches().values())
        if not branches or self.state.chosen_branch:
            return None
        first_branch = min(self.state.children.index(branch) for branch in branches)
        top = leaf
        while top.parent is not self.state:
            assert top.parent is not None
            top = top.parent
        if self.state.children.index(top) < first_branch:
            return None
        definition = self.state.definition
        return (
            f"the door type is not known: the behavior scene has no established "
            f"'{definition.door_frame_object_name}' with a door type, so no branch is chosen"
        )


def _first_leaf(node: NodeState) -> NodeState | None:
    return next((state for state in node.walk() if state.definition.is_leaf), None)
