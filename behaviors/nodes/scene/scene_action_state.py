"""Runtime state of the SceneAction node type."""

from __future__ import annotations

from behaviors.fields.field_spec import StatusSpec
from behaviors.nodes.base.action_node_state import ActionNodeState
from behaviors.nodes.scene.scene_action_definition import SceneActionDefinition
from behaviors.values.scalar_types import Boolean, Integer


class SceneActionState(ActionNodeState[SceneActionDefinition]):
    """Runtime state of a scene action: progress of establishing its object; robot-written."""

    definition_type = SceneActionDefinition

    history_size = StatusSpec(
        "historySize", Integer(minimum=0), 0, "detections accumulated for the object so far"
    )
    object_established = StatusSpec(
        "objectEstablished", Boolean(), False, "whether the object exists in the behavior scene"
    )
