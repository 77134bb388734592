"""AI2R: links the tree to an external reasoning module over LCM command and status."""

from __future__ import annotations

from behaviors.fields.field_spec import FieldSpec
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.values.scalar_types import Boolean, Integer


class AI2RNodeDefinition(NodeDefinition):
    """AI2R: links the tree to an external reasoning module over LCM command and status."""

    json_type = "AI2RNodeDefinition"
    wire_type_byte = 7
    stem = "ai2r_node"

    randomize_gotos = FieldSpec(
        "randomizeGotos",
        Boolean(),
        False,
        "pick repeated goto targets at random, for data collection",
    )
    random_seed = FieldSpec("randomSeed", Integer(minimum=0), 0, "seed of the goto randomization")
