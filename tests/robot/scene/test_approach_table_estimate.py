"""The approach table frame lands at the table's near edge."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from robot.scene.approach_table_estimate import TableNotFound, estimate_approach_table
from tests.robot.scene.conftest import perceive


def test_the_table_edge_is_found_ahead_of_the_pelvis() -> None:
    view = perceive("table", 1, neck_pitch_deg=30.0, distance_m=1.2, yaw_deg=10.0)
    pelvis = pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.9]))
    table = estimate_approach_table(pelvis, view.points_m, 0.0, 40, 3.0)
    rotation = table.pose_in_world.rotation
    assert math.degrees(math.atan2(rotation[1, 0], rotation[0, 0])) == pytest.approx(10.0, abs=3.0)
    # on the near edge: 0.4 m short of the table's centre along the table's x, on the ground
    table_x = np.array([math.cos(math.radians(10.0)), math.sin(math.radians(10.0))])
    along = float((table.pose_in_world.translation[:2] - [1.2, 0.0]) @ table_x)
    assert along == pytest.approx(-0.4, abs=0.03)
    assert table.pose_in_world.translation[2] == 0.0


def test_no_table_within_the_limit_is_said() -> None:
    view = perceive("table", 1, neck_pitch_deg=30.0, distance_m=1.2)
    pelvis = pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.9]))
    with pytest.raises(TableNotFound, match="no table within 0.5 m"):
        estimate_approach_table(pelvis, view.points_m, 0.0, 40, 0.5)
