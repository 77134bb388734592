"""Behaviors from the library run end to end on a robot session (the kinematic robot here)."""

from __future__ import annotations

import pytest

from behaviors.io.behavior_file_loader import BehaviorFileLoader
from robot.demo.behavior_demo import run_behavior


@pytest.mark.slow
def test_look_around_runs_every_leaf_on_the_kinematic_robot() -> None:
    run = run_behavior(BehaviorFileLoader().load("look/LookAround.json").root, echo=False)
    assert run.succeeded, run.failures
    assert run.robot == "kinematic" and run.diagnostics == []
    assert run.started == run.leaves == 9
    assert 10.0 < run.robot_time_s < 20.0  # the authored durations, not host speed


@pytest.mark.slow
def test_a_behavior_that_needs_perception_fails_and_says_why() -> None:
    run = run_behavior(BehaviorFileLoader().load("table/ApproachTable.json").root, echo=False)
    assert not run.succeeded
    assert run.failures == [
        "Find table edge: 'TableEdge' not perceived after 3 s: no point cloud from perception "
        "yet; no DETECTIONS have arrived from perception (is bin/perception running?)"
    ]


@pytest.mark.slow
def test_a_run_that_outlasts_its_limit_says_so() -> None:
    run = run_behavior(
        BehaviorFileLoader().load("look/LookAround.json").root, limit_s=2.0, echo=False
    )
    assert not run.succeeded and run.timed_out
    assert run.failures == []
    assert 2.0 <= run.robot_time_s < 2.1
