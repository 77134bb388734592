"""Field forms: which input each value type gets, and range checks before anything is sent."""

from __future__ import annotations

import pytest
from operator_ui.widgets.field_forms import form_of, label_of, parse, shown

from behaviors.nodes.control.goto_node_definition import GotoNodeDefinition
from behaviors.nodes.motion.arm_action_definition import ArmActionDefinition
from behaviors.nodes.motion.neck_action_definition import NeckActionDefinition
from behaviors.nodes.motion.wait_action_definition import WaitActionDefinition
from behaviors.values.value_error import InvalidValueError


def test_each_value_type_gets_its_input() -> None:
    arm = ArmActionDefinition
    assert form_of(arm.spec("side")) == "choice"
    assert form_of(arm.spec("palmParentFrameName")) == "frame"
    assert form_of(arm.spec("palmPose")) == "json"
    assert form_of(arm.spec("executeAfterAction")) == "node"
    assert form_of(GotoNodeDefinition.spec("nodeToGoto")) == "node"
    assert form_of(NeckActionDefinition.spec("pitchInDegrees")) == "number"
    assert form_of(NeckActionDefinition.spec("name")) == "text"
    assert label_of(NeckActionDefinition.spec("pitchInDegrees")) == "pitchInDegrees [deg]"
    assert (
        label_of(ArmActionDefinition.spec("jointAnglesInDegrees")) == "jointAnglesInDegrees [deg]"
    )


def test_values_round_trip_through_their_inputs() -> None:
    spec = ArmActionDefinition.spec("palmPose")
    value = ArmActionDefinition().palm_pose
    assert parse(spec, shown(spec, value)) == value
    duration = WaitActionDefinition.spec("waitDuration")
    assert parse(duration, 2.5) == 2.5


def test_bad_input_is_refused_before_sending_with_the_field_named() -> None:
    with pytest.raises(InvalidValueError, match="waitDuration.*at least 0"):
        parse(WaitActionDefinition.spec("waitDuration"), -1.0)
    with pytest.raises(InvalidValueError, match="palmPose: not JSON"):
        parse(ArmActionDefinition.spec("palmPose"), "{x: 1")
    with pytest.raises(InvalidValueError, match="unknown field 'q'"):
        parse(ArmActionDefinition.spec("palmPose"), '{"q": 1}')
    with pytest.raises(InvalidValueError, match="LEFT, RIGHT"):
        parse(ArmActionDefinition.spec("side"), "UP")
