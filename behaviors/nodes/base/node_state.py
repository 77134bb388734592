"""The runtime part of every node: identity, activity, logs, and robot-owned status."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any, ClassVar, Generic, TypeVar

from behaviors.fields.field_holder import FieldHolder
from behaviors.fields.field_spec import StatusSpec
from behaviors.fields.replica_role import ReplicaRole
from behaviors.fields.robot_owned_field import RobotOwnedField
from behaviors.nodes.base.common_values import LOG_MESSAGE, LOG_MESSAGES
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.values.record import lcm_class
from behaviors.values.scalar_types import Boolean
from behaviors.values.value_error import InvalidValueError

MAX_LOG_MESSAGES = 20

DefinitionT = TypeVar("DefinitionT", bound=NodeDefinition)


class NodeState(FieldHolder, Generic[DefinitionT]):
    """Runtime state over one definition, generic in the definition's type.

    A node type's state names its definition type twice: as the type argument, for the type
    checker (``WaitActionState(ActionNodeState[WaitActionDefinition])``, so that an executor's
    ``self.state.definition`` is a ``WaitActionDefinition``), and as ``definition_type``,
    checked when a state is built.

    Written by the robot: every ``StatusSpec`` field (here ``isActive`` and the recent log
    messages). Written by either side: the definition's fields. The node id is assigned once, by
    whichever replica created the node, and never changes.

    Attributes:
        definition: the authored content this state runs.
        id: the node's id, unique across replicas.
        children: child states, in the same order as ``definition.children``.
        parent: the parent state, or None for the root.
    """

    definition_type: ClassVar[type[NodeDefinition]] = NodeDefinition

    is_active = StatusSpec(
        "isActive",
        Boolean(),
        True,
        "false on a branch a door traversal did not choose: execution skips its leaves",
    )
    recent_log_messages = StatusSpec(
        "recentLogMessages", LOG_MESSAGES, (), f"the last {MAX_LOG_MESSAGES} messages of this node"
    )

    def __init__(
        self, definition: DefinitionT, node_id: int, role: ReplicaRole = ReplicaRole.ROBOT
    ) -> None:
        if not isinstance(definition, self.definition_type):
            raise TypeError(
                f"{type(self).__name__} runs a {self.definition_type.__name__}, "
                f"not a {type(definition).__name__}"
            )
        super().__init__(definition.stamper, role)
        self.definition: DefinitionT = definition
        self.id = node_id
        self.children: list[NodeState[Any]] = []
        self.parent: NodeState[Any] | None = None

    @classmethod
    def lcm_type_name(cls) -> str:
        """Name of the LCM struct carrying this state, e.g. ``wait_action_state_t``."""
        return cls.definition_type.stem + "_state_t"

    def log(self, level: str, message: str, time_s: float) -> None:
        """Append a message to this node's recent log (robot side only)."""
        entry = LOG_MESSAGE.validate({"level": level, "message": message, "timeS": time_s})
        self.recent_log_messages = (*self.recent_log_messages, entry)[-MAX_LOG_MESSAGES:]

    def walk(self) -> Iterator[NodeState[Any]]:
        """This state and every state below it, depth first."""
        stack: list[NodeState[Any]] = [self]
        while stack:
            state = stack.pop()
            yield state
            stack.extend(reversed(state.children))

    def to_lcm(self) -> Any:
        """The full typed payload: id, status, and definition."""
        return self.payload_message(self.id, self.definition, self.values())

    @classmethod
    def payload_message(
        cls, node_id: int, definition: NodeDefinition, status: dict[str, Any]
    ) -> Any:
        """The LCM payload of a node of this type from its parts."""
        message = lcm_class(cls.lcm_type_name())()
        message.id = node_id
        for spec in cls.specs:
            spec.value_type.to_lcm(message, spec.lcm_name, status[spec.json_name])
        message.definition = definition.to_lcm()
        return message

    @classmethod
    def read_payload(cls, message: Any) -> tuple[NodeDefinition, dict[str, Any]]:
        """The definition and status carried by a payload; raises InvalidValueError."""
        return cls.definition_type.from_lcm(message.definition), cls.read_status(message)

    @classmethod
    def read_status(cls, message: Any) -> dict[str, Any]:
        """The status carried by a payload; raises InvalidValueError."""
        status = {}
        for spec in cls.specs:
            try:
                status[spec.json_name] = spec.value_type.from_lcm(message, spec.lcm_name)
            except InvalidValueError as error:
                raise error.under(spec.json_name) from None
        return status

    def mirror(self, status: dict[str, Any]) -> None:
        """Take the robot's status values (operator side)."""
        for name, value in status.items():
            field = self.fields[name]
            assert isinstance(field, RobotOwnedField)
            field.mirror(value)

    def mirror_lcm(self, message: Any) -> None:
        """Take the robot's status from a received payload (operator side); all or nothing."""
        self.mirror(self.read_payload(message)[1])

    @property
    def name(self) -> str:
        """The definition's name."""
        return str(self.definition.name)

    def __repr__(self) -> str:
        return f"{type(self).__name__}(id={self.id}, name={self.name!r})"
