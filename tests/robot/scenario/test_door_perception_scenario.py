"""bin/scenario door_perception: the full stack identifies the door, judged by ground truth."""

from __future__ import annotations

import pytest

from robot.scenario.door_perception_scenario import DoorPerceptionScenario, identification_tree
from robot.scenario.scenario_errors import ScenarioParameterError
from robot.scenario.scenario_registry import scenario


def test_the_identification_tree_configures_the_detector_first() -> None:
    tree = identification_tree("door_segmentation_net")
    names = [child.name for child in tree.children]
    assert names == [
        "Configure detection",
        "Look at door",
        "Acquire YOLO door panel",
        "Acquire YOLO door lever",
        "Set up door panel",
        "Set up door frame",
    ]
    assert tree.children[0].scene_object_definition["yoloModelName"] == "door_segmentation_net"
    assert tree.children[2].scene_object_definition["yoloModelName"] == "door_segmentation_net"


def test_bad_parameters_are_refused_with_the_valid_ones() -> None:
    definition = scenario("door_perception")
    with pytest.raises(ScenarioParameterError, match="valid: LEFT, RIGHT"):
        definition.string_parameters({"hinge": "UP"})
    with pytest.raises(ScenarioParameterError, match="open_angle_deg must be 0 to 90"):
        definition.parameters({"open_angle_deg": "120"})


@pytest.mark.slow
def test_a_right_pull_door_ajar_is_identified_within_the_bounds() -> None:
    definition = scenario("door_perception")
    overrides = {"hinge": "RIGHT", "opening": "PULL", "open_angle_deg": "15"}
    result = DoorPerceptionScenario(
        definition,
        definition.parameters(overrides),
        definition.string_parameters(overrides),
        seed=2,
    ).run()
    assert result.success, result.failures
    assert result.metrics["door_type_correct"] == 1.0
    assert result.metrics["open_angle_error_deg"] < 5.0
    assert result.metrics["perception_rejected"] == 0.0
