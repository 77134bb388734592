"""Mimic: replays a recorded whole-body trajectory aligned to the current mid-feet pose."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.action_node_definition import ActionNodeDefinition
from behaviors.values.scalar_types import Choice, Number, Text


class MimicActionDefinition(ActionNodeDefinition):
    """Mimic: replays a recorded whole-body trajectory aligned to the current mid-feet pose."""

    json_type = "MimicActionDefinition"
    wire_type_byte = 20
    stem = "mimic_action"

    mode = FieldSpec(
        "mode",
        Choice("REPLAY", "EXIT"),
        "REPLAY",
        "replay the trajectory, or request a transition out of replay",
    )
    trajectory_file = FieldSpec(
        "trajectoryFile", Text(), "", "recorded trajectory, relative to the library root"
    )
    playback_speed = FieldSpec(
        "playbackSpeed", Number("", minimum=0.01), 1.0, "1 plays at the recorded speed"
    )
