"""Fixtures of the whole-body controller tests: the robot description and pinocchio model."""

from __future__ import annotations

import numpy as np
import pytest

from robot.control.wholebody.whole_body_model import WholeBodyModel
from robot.model import load_robot_description
from robot.model.robot_description import RobotDescription


@pytest.fixture(scope="session")
def description() -> RobotDescription:
    return load_robot_description()


@pytest.fixture(scope="session")
def standing_q(description: RobotDescription) -> np.ndarray:
    """The standing configuration in pinocchio's layout (quaternion x y z w)."""
    return np.array(
        [0.0, 0.0, description.standing_pelvis_height_m, 0.0, 0.0, 0.0, 1.0]
        + list(description.standing_posture)
    )


@pytest.fixture()
def standing_model(description: RobotDescription, standing_q: np.ndarray) -> WholeBodyModel:
    """A fresh model, updated at the standing posture at rest."""
    model = WholeBodyModel(description)
    model.update(standing_q, np.zeros(model.nv))
    return model
