"""Tests of the worlds: every world builds and loads, parameters change it, the door works."""

from __future__ import annotations

import itertools

import mujoco
import numpy as np
import pytest

from robot.model import RobotModelError, UnknownNameError
from robot.model.door_latch import (
    DOOR_HINGE_JOINT,
    DOOR_LATCH_EQUALITY,
    DOOR_LEVER_JOINT,
    DOOR_LEVER_RELEASE_ANGLE_NUMERIC,
    DOOR_LEVER_RELEASE_ANGLE_RAD,
    next_latch_engaged,
)
from robot.model.worlds import WORLDS, build_world, world_parameters

DOOR_VARIANTS = list(itertools.product(("LEFT", "RIGHT"), ("PUSH", "PULL")))


def _load(name: str, seed: int = 0, **params: object) -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_string(build_world(name, seed=seed, **params))


@pytest.mark.parametrize("name", sorted(WORLDS))
@pytest.mark.parametrize("seed", [0, 1, 42])
def test_every_world_builds_and_loads_with_the_robot(name: str, seed: int) -> None:
    model = _load(name, seed)
    assert model.body("pelvis").id > 0
    assert model.geom("floor").type == mujoco.mjtGeom.mjGEOM_PLANE
    assert model.nlight >= 1
    data = mujoco.MjData(model)
    mujoco.mj_step(model, data)


def test_world_text_is_deterministic_in_the_seed() -> None:
    assert build_world("door", seed=3) == build_world("door", seed=3)
    assert build_world("door", seed=3) != build_world("door", seed=4)
    assert build_world("door", seed=3, pose_jitter_m=0.0, yaw_jitter_deg=0.0) == build_world(
        "door", seed=4, pose_jitter_m=0.0, yaw_jitter_deg=0.0
    )


def test_unknown_world_lists_the_known_ones() -> None:
    with pytest.raises(UnknownNameError, match="did you mean 'door'.*known: door, flat, table"):
        build_world("dor")


def test_unknown_parameter_lists_the_valid_ones() -> None:
    with pytest.raises(
        UnknownNameError, match="parameter of world 'door'.*hinge, open_angle_deg, opening"
    ):
        build_world("door", hnge="LEFT")
    assert "height_m" in world_parameters("table")


def test_bad_parameter_values_are_rejected() -> None:
    with pytest.raises(RobotModelError, match="LEFT, RIGHT"):
        build_world("door", hinge="UP")
    with pytest.raises(RobotModelError, match="positive"):
        build_world("table", height_m=-1.0)
    with pytest.raises(RobotModelError, match="open_angle_deg.*0 to 100"):
        build_world("door", open_angle_deg=120.0)


def test_door_pose_stays_within_the_jitter() -> None:
    for seed in range(5):
        model = _load("door", seed)
        data = mujoco.MjData(model)
        mujoco.mj_kinematics(model, data)
        frame = model.body("door_frame").id
        x_m, y_m = data.xpos[frame][:2]
        yaw_rad = np.arctan2(data.xmat[frame][3], data.xmat[frame][0])
        assert abs(x_m - 1.5) <= 0.03 and abs(y_m) <= 0.03
        assert abs(np.degrees(yaw_rad)) <= 3.0


@pytest.mark.parametrize(("hinge", "opening"), DOOR_VARIANTS)
def test_door_geometry_follows_hinge_and_opening(hinge: str, opening: str) -> None:
    model = _load("door", hinge=hinge, opening=opening, pose_jitter_m=0.0, yaw_jitter_deg=0.0)
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    hinge_y = data.xpos[model.body("door_panel").id][1]
    assert np.sign(hinge_y) == (1.0 if hinge == "LEFT" else -1.0)
    # the stop sits on the face the door does not open towards, the panel on the other
    panel_x = data.geom_xpos[model.geom("door_panel").id][0] - 1.5
    stop_x = data.geom_xpos[model.geom("door_frame_stop_left").id][0] - 1.5
    away = 1.0 if opening == "PUSH" else -1.0
    assert np.sign(panel_x) == away and np.sign(stop_x) == -away
    lever = data.geom_xpos[model.geom("door_lever").id]
    assert lever[0] < 1.5 and 0.9 < lever[2] < 1.1
    assert model.numeric(DOOR_LEVER_RELEASE_ANGLE_NUMERIC).data[0] == DOOR_LEVER_RELEASE_ANGLE_RAD
    for name in ("door_frame_post_left", "door_frame_post_right", "door_frame_header"):
        assert model.geom(name).id >= 0


def test_closing_stiffness_parameter_sets_the_hinge_spring() -> None:
    model = _load("door", closing_stiffness_nm_per_rad=25.0)
    assert model.jnt_stiffness[model.joint(DOOR_HINGE_JOINT).id] == 25.0


@pytest.mark.parametrize(("hinge", "opening"), DOOR_VARIANTS)
def test_door_holds_while_latched_opens_after_the_lever_and_swings_shut(
    hinge: str, opening: str
) -> None:
    model = _load("door", seed=1, hinge=hinge, opening=opening)
    data = mujoco.MjData(model)
    data.qpos[0] = -3.0  # the uncontrolled robot falls, so it falls away from the door
    hinge_q = model.joint(DOOR_HINGE_JOINT).qposadr[0]
    lever_q = model.joint(DOOR_LEVER_JOINT).qposadr[0]
    lever_v = model.joint(DOOR_LEVER_JOINT).dofadr[0]
    latch = model.equality(DOOR_LATCH_EQUALITY).id
    panel = model.body("door_panel").id
    mujoco.mj_kinematics(model, data)
    away = data.xmat[model.body("door_frame").id].reshape(3, 3)[:, 0].copy()
    push = away if opening == "PUSH" else -away
    engaged = bool(data.eq_active[latch])

    def run(duration_s: float, force_n: float, lever_nm: float) -> None:
        nonlocal engaged
        for _ in range(int(duration_s / model.opt.timestep)):
            data.qfrc_applied[:] = 0.0
            handle = data.site_xpos[model.site("door_handle").id]
            mujoco.mj_applyFT(
                model, data, force_n * push, np.zeros(3), handle, panel, data.qfrc_applied
            )
            data.qfrc_applied[lever_v] += lever_nm
            engaged = next_latch_engaged(engaged, data.qpos[lever_q], data.qpos[hinge_q])
            data.eq_active[latch] = engaged
            mujoco.mj_step(model, data)

    assert engaged
    run(1.0, 40.0, 0.0)
    assert abs(data.qpos[hinge_q]) < np.radians(1.0)
    run(0.5, 40.0, 2.5)
    assert not engaged
    run(1.5, 40.0, 0.0)
    assert data.qpos[hinge_q] > np.radians(45.0)
    edge = (
        data.geom_xpos[model.geom("door_lever_spindle").id] - data.xpos[model.body("door_frame").id]
    )
    assert edge @ push > 0.5
    run(6.0, 0.0, 0.0)
    assert engaged
    assert abs(data.qpos[hinge_q]) < np.radians(1.0)


def test_latch_releases_past_the_release_angle_and_catches_only_when_closed() -> None:
    assert next_latch_engaged(True, 0.1, 0.0)
    assert not next_latch_engaged(True, DOOR_LEVER_RELEASE_ANGLE_RAD, 0.0)
    assert not next_latch_engaged(False, 0.0, 0.5)
    assert next_latch_engaged(False, 0.0, 0.01)
    assert not next_latch_engaged(False, 1.0, 0.0)


@pytest.mark.parametrize("height_m", [0.6, 0.75, 0.9])
def test_table_height_and_objects_resting_on_it(height_m: float) -> None:
    model = _load("table", seed=2, height_m=height_m, yaw_deg=20.0, lateral_m=0.1)
    data = mujoco.MjData(model)
    data.qpos[0] = -3.0
    for _ in range(250):
        mujoco.mj_step(model, data)
    top = model.geom("table_top")
    top_z = data.geom_xpos[top.id][2] + top.size[2]
    assert top_z == pytest.approx(height_m)
    cup = model.geom("cup")
    assert data.geom_xpos[cup.id][2] - cup.size[1] == pytest.approx(height_m, abs=0.005)
    assert model.geom("box").id >= 0


@pytest.mark.parametrize("with_objects", [False, "false", "0"])
def test_table_without_objects(with_objects: object) -> None:
    model = _load("table", with_objects=with_objects)
    with pytest.raises(KeyError):
        model.geom("cup")


def test_parameters_given_as_text_are_parsed() -> None:
    model = _load("door", hinge="right", opening="pull", width_m="1.0")
    assert model.geom("door_panel").size[1] == pytest.approx(0.495)
