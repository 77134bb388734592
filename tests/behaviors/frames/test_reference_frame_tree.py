"""Tests of ReferenceFrameTree: transform identities, derivatives, errors that change nothing."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given
from hypothesis import strategies as st

from behaviors.frames import (
    WORLD_FRAME_NAME,
    FrameError,
    Pose3D,
    ReferenceFrame,
    ReferenceFrameTree,
    UnknownFrameError,
)

poses = st.builds(
    Pose3D,
    x=st.floats(-5.0, 5.0),
    y=st.floats(-5.0, 5.0),
    z=st.floats(-5.0, 5.0),
    yaw_deg=st.floats(-180.0, 180.0),
    pitch_deg=st.floats(-180.0, 180.0),
    roll_deg=st.floats(-180.0, 180.0),
)


@st.composite
def random_trees(draw: st.DrawFn, max_frames: int = 8) -> ReferenceFrameTree:
    """A tree of frames f0..fn, each under the world or an earlier frame, at random poses."""
    tree = ReferenceFrameTree()
    frame_count = draw(st.integers(1, max_frames))
    for index in range(frame_count):
        parent_index = draw(st.integers(-1, index - 1))
        parent = WORLD_FRAME_NAME if parent_index < 0 else f"f{parent_index}"
        tree.add(f"f{index}", parent, draw(poses).to_se3())
    return tree


def frame_names(tree: ReferenceFrameTree) -> st.SearchStrategy[str]:
    return st.sampled_from(tree.names())


def assert_se3_close(actual: pin.SE3, expected: pin.SE3, atol: float = 1e-9) -> None:
    np.testing.assert_allclose(actual.homogeneous, expected.homogeneous, atol=atol)


def skew(vector: np.ndarray) -> np.ndarray:
    x, y, z = vector
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def snapshot(tree: ReferenceFrameTree) -> dict[str, tuple[str | None, tuple[str, ...], list]]:
    """Everything observable about the tree, to prove a rejected call changed nothing."""
    return {
        name: (
            tree.parent_of(name),
            tree.children_of(name),
            tree.frame(name).transform_to_parent.homogeneous.tolist(),
        )
        for name in tree.names()
    }


@pytest.fixture
def robot_tree() -> ReferenceFrameTree:
    """World -> Pelvis -> Chest -> LeftHand, and World -> door_panel."""
    tree = ReferenceFrameTree()
    tree.add("Pelvis", "World", Pose3D(x=1.0, y=2.0, z=0.9, yaw_deg=90.0).to_se3())
    tree.add("Chest", "Pelvis", Pose3D(z=0.3).to_se3())
    tree.add("LeftHand", "Chest", Pose3D(x=0.5, y=0.2).to_se3())
    tree.add("door_panel", "World", Pose3D(x=3.0, yaw_deg=180.0).to_se3())
    return tree


def test_new_tree_has_only_the_world_root() -> None:
    tree = ReferenceFrameTree()
    assert tree.names() == ("World",)
    assert tree.has("World") and "World" in tree and len(tree) == 1
    assert tree.parent_of("World") is None
    assert tree.world_frame_name == WORLD_FRAME_NAME == "World"
    assert tree.pose_in_world("World").isIdentity()


def test_added_frames_are_listed_with_their_parents(robot_tree: ReferenceFrameTree) -> None:
    assert robot_tree.names() == ("Chest", "LeftHand", "Pelvis", "World", "door_panel")
    assert robot_tree.parent_of("LeftHand") == "Chest"
    assert robot_tree.children_of("World") == ("Pelvis", "door_panel")
    assert not robot_tree.has("RightHand")


def test_transform_maps_child_coordinates_into_the_target_frame(
    robot_tree: ReferenceFrameTree,
) -> None:
    # The pelvis is yawed 90 deg, so the hand's +0.5 m along chest x is +0.5 m along world y.
    hand_in_world = robot_tree.pose_in_world("LeftHand")
    np.testing.assert_allclose(hand_in_world.translation, [1.0 - 0.2, 2.0 + 0.5, 1.2], atol=1e-12)
    transform_hand_to_chest = robot_tree.transform("LeftHand", "Chest")
    np.testing.assert_allclose(transform_hand_to_chest.act(np.zeros(3)), [0.5, 0.2, 0.0])
    point_in_hand = np.array([0.1, 0.0, 0.0])
    point_in_world = hand_in_world.act(point_in_hand)
    transform_hand_to_door = robot_tree.transform("LeftHand", "door_panel")
    np.testing.assert_allclose(
        transform_hand_to_door.act(point_in_hand),
        robot_tree.pose_in_world("door_panel").actInv(point_in_world),
        atol=1e-12,
    )


def test_transform_to_itself_is_identity(robot_tree: ReferenceFrameTree) -> None:
    for name in robot_tree.names():
        assert robot_tree.transform(name, name).isIdentity()


def test_transform_child_to_parent_is_its_stored_transform(robot_tree: ReferenceFrameTree) -> None:
    for name in robot_tree.names():
        parent = robot_tree.parent_of(name)
        if parent is not None:
            assert_se3_close(
                robot_tree.transform(name, parent), robot_tree.frame(name).transform_to_parent
            )


@given(st.data())
def test_transform_is_the_inverse_of_the_reverse_transform(data: st.DataObject) -> None:
    tree = data.draw(random_trees())
    frame_a = data.draw(frame_names(tree))
    frame_b = data.draw(frame_names(tree))
    assert_se3_close(tree.transform(frame_a, frame_b), tree.transform(frame_b, frame_a).inverse())
    assert (tree.transform(frame_a, frame_b) * tree.transform(frame_b, frame_a)).isIdentity(1e-9)


@given(st.data())
def test_transforms_compose_through_any_intermediate_frame(data: st.DataObject) -> None:
    tree = data.draw(random_trees())
    frame_a, frame_b, frame_c = (data.draw(frame_names(tree)) for _ in range(3))
    assert_se3_close(
        tree.transform(frame_a, frame_c),
        tree.transform(frame_b, frame_c) * tree.transform(frame_a, frame_b),
    )


@given(st.data())
def test_common_ancestor_path_agrees_with_world_path(data: st.DataObject) -> None:
    tree = data.draw(random_trees())
    frame_a = data.draw(frame_names(tree))
    frame_b = data.draw(frame_names(tree))
    via_world = tree.pose_in_world(frame_b).inverse() * tree.pose_in_world(frame_a)
    assert_se3_close(tree.transform(frame_a, frame_b), via_world)


@given(st.data())
def test_pose_in_world_is_the_product_of_parent_transforms(data: st.DataObject) -> None:
    tree = data.draw(random_trees())
    name = data.draw(frame_names(tree))
    expected = pin.SE3.Identity()
    current: str | None = name
    while current is not None:
        expected = tree.frame(current).transform_to_parent * expected
        current = tree.parent_of(current)
    assert_se3_close(tree.pose_in_world(name), expected)


def test_siblings_far_from_world_keep_full_precision() -> None:
    # After a long walk the robot is far from the origin; hand-to-handle must not lose digits.
    tree = ReferenceFrameTree()
    tree.add("Odometry", "World", Pose3D(x=1.0e7, y=-3.0e6, yaw_deg=33.0).to_se3())
    hand = Pose3D(x=0.123456789, y=0.2, z=1.1, yaw_deg=10.0).to_se3()
    handle = Pose3D(x=0.5, y=0.2000001, z=1.0, roll_deg=5.0).to_se3()
    tree.add("Hand", "Odometry", hand)
    tree.add("Handle", "Odometry", handle)
    local = handle.inverse() * hand
    assert_se3_close(tree.transform("Hand", "Handle"), local, atol=1e-14)


@given(st.data())
def test_express_reexpresses_a_pose_between_frames(data: st.DataObject) -> None:
    tree = data.draw(random_trees())
    in_frame = data.draw(frame_names(tree))
    target_frame = data.draw(frame_names(tree))
    pose_in_frame = data.draw(poses).to_se3()
    expressed = tree.express(pose_in_frame, in_frame, target_frame)
    assert_se3_close(
        tree.pose_in_world(target_frame) * expressed, tree.pose_in_world(in_frame) * pose_in_frame
    )
    assert_se3_close(tree.express(expressed, target_frame, in_frame), pose_in_frame)


@given(st.data())
def test_resolve_puts_an_authored_pose_in_world(data: st.DataObject) -> None:
    tree = data.draw(random_trees())
    parent_frame = data.draw(frame_names(tree))
    pose = data.draw(poses)
    resolved = tree.resolve(pose, parent_frame)
    assert_se3_close(resolved, tree.express(pose.to_se3(), parent_frame, WORLD_FRAME_NAME))
    assert_se3_close(tree.pose_in_world(parent_frame).inverse() * resolved, pose.to_se3())


def test_resolve_follows_a_moved_object(robot_tree: ReferenceFrameTree) -> None:
    grasp = Pose3D(x=-0.4, z=1.0)
    before = robot_tree.resolve(grasp, "door_panel")
    robot_tree.update("door_panel", Pose3D(x=3.0, y=1.0, yaw_deg=180.0).to_se3())
    after = robot_tree.resolve(grasp, "door_panel")
    np.testing.assert_allclose(after.translation - before.translation, [0.0, 1.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(after.translation, [3.4, 1.0, 1.0], atol=1e-12)


def test_update_moves_the_frame_and_its_descendants(robot_tree: ReferenceFrameTree) -> None:
    hand_in_pelvis = robot_tree.transform("LeftHand", "Pelvis")
    robot_tree.update("Pelvis", Pose3D(x=5.0).to_se3())
    np.testing.assert_allclose(robot_tree.pose_in_world("Pelvis").translation, [5.0, 0.0, 0.0])
    assert_se3_close(robot_tree.transform("LeftHand", "Pelvis"), hand_in_pelvis)
    np.testing.assert_allclose(robot_tree.pose_in_world("LeftHand").translation, [5.5, 0.2, 0.3])


def test_tree_keeps_its_own_copy_of_transforms(robot_tree: ReferenceFrameTree) -> None:
    transform = Pose3D(x=1.0).to_se3()
    robot_tree.add("Camera", "Chest", transform)
    transform.translation = np.array([9.0, 9.0, 9.0])
    robot_tree.frame("Camera").transform_to_parent.translation = np.array([7.0, 7.0, 7.0])
    np.testing.assert_allclose(robot_tree.transform("Camera", "Chest").translation, [1.0, 0, 0])


def central_difference(
    function: Callable[[float], np.ndarray], value: float, step: float = 1e-6
) -> np.ndarray:
    """Central difference of an array-valued function of one scalar."""
    return (function(value + step) - function(value - step)) / (2.0 * step)


@pytest.mark.parametrize("yaw_deg", [0.0, 35.0, -150.0])
def test_world_position_derivative_wrt_parent_yaw_is_axis_cross_lever_arm(yaw_deg: float) -> None:
    # Grandparent G (tilted) -> parent P (yaw varies) -> child C. Yawing P turns C about G's z
    # axis through P's origin: dp_C/dyaw = (R_G z) x (p_C - p_P), all in world.
    tree = ReferenceFrameTree()
    grandparent_pose = Pose3D(x=0.3, y=-1.0, z=2.0, yaw_deg=20, pitch_deg=30, roll_deg=-40)
    tree.add("G", "World", grandparent_pose.to_se3())
    parent_pose = Pose3D(x=0.7, y=0.1, z=-0.2, yaw_deg=yaw_deg, pitch_deg=15.0, roll_deg=5.0)
    tree.add("P", "G", parent_pose.to_se3())
    tree.add("C", "P", Pose3D(x=0.4, y=-0.3, z=0.25, yaw_deg=60.0).to_se3())

    def set_parent_yaw(yaw_rad: float) -> None:
        moved = dataclasses.replace(parent_pose, yaw_deg=math.degrees(yaw_rad))
        tree.update("P", moved.to_se3())

    def child_position_m(yaw_rad: float) -> np.ndarray:
        set_parent_yaw(yaw_rad)
        return tree.pose_in_world("C").translation.copy()

    def child_rotation(yaw_rad: float) -> np.ndarray:
        set_parent_yaw(yaw_rad)
        return tree.pose_in_world("C").rotation.copy()

    yaw_rad = math.radians(yaw_deg)
    numeric_velocity = central_difference(child_position_m, yaw_rad)
    numeric_rotation_rate = central_difference(child_rotation, yaw_rad)

    set_parent_yaw(yaw_rad)
    yaw_axis_in_world = tree.pose_in_world("G").rotation @ np.array([0.0, 0.0, 1.0])
    lever_arm_m = tree.pose_in_world("C").translation - tree.pose_in_world("P").translation
    np.testing.assert_allclose(
        numeric_velocity, np.cross(yaw_axis_in_world, lever_arm_m), atol=1e-8
    )
    np.testing.assert_allclose(
        numeric_rotation_rate, skew(yaw_axis_in_world) @ tree.pose_in_world("C").rotation, atol=1e-8
    )


def test_unknown_frame_error_suggests_the_closest_name_and_lists_known_frames() -> None:
    tree = ReferenceFrameTree()
    tree.add("Chest", "World", pin.SE3.Identity())
    tree.add("door_panel", "World", pin.SE3.Identity())
    with pytest.raises(UnknownFrameError) as caught:
        tree.pose_in_world("door_pnael")
    assert str(caught.value) == (
        "unknown frame 'door_pnael'; did you mean 'door_panel'? known: Chest, World, door_panel"
    )
    assert caught.value.name == "door_pnael"
    assert caught.value.suggestion == "door_panel"
    assert isinstance(caught.value, FrameError) and isinstance(caught.value, ValueError)


def test_unknown_frame_error_without_a_close_name_only_lists_known_frames() -> None:
    tree = ReferenceFrameTree()
    with pytest.raises(UnknownFrameError, match=r"^unknown frame 'zzz'; known: World$"):
        tree.transform("World", "zzz")


@pytest.mark.parametrize(
    "call",
    [
        lambda tree: tree.transform("Chst", "World"),
        lambda tree: tree.transform("World", "Chst"),
        lambda tree: tree.pose_in_world("Chst"),
        lambda tree: tree.express(pin.SE3.Identity(), "Chst", "World"),
        lambda tree: tree.express(pin.SE3.Identity(), "World", "Chst"),
        lambda tree: tree.resolve(Pose3D(), "Chst"),
        lambda tree: tree.parent_of("Chst"),
        lambda tree: tree.children_of("Chst"),
        lambda tree: tree.frame("Chst"),
        lambda tree: tree.update("Chst", pin.SE3.Identity()),
        lambda tree: tree.remove("Chst"),
        lambda tree: tree.add("Hand", "Chst", pin.SE3.Identity()),
    ],
)
def test_every_lookup_names_the_unknown_frame(
    robot_tree: ReferenceFrameTree, call: Callable[[ReferenceFrameTree], object]
) -> None:
    before = snapshot(robot_tree)
    with pytest.raises(UnknownFrameError, match=r"unknown frame 'Chst'; did you mean 'Chest'\?"):
        call(robot_tree)
    assert snapshot(robot_tree) == before


def nan_translation() -> pin.SE3:
    return pin.SE3(np.eye(3), np.array([0.0, math.nan, 0.0]))


def inf_rotation() -> pin.SE3:
    rotation = np.eye(3)
    rotation[0, 1] = math.inf
    return pin.SE3(rotation, np.zeros(3))


def scaled_rotation() -> pin.SE3:
    return pin.SE3(2.0 * np.eye(3), np.zeros(3))


def mirrored_rotation() -> pin.SE3:
    return pin.SE3(np.diag([1.0, 1.0, -1.0]), np.zeros(3))


@pytest.mark.parametrize(
    "name, parent, transform, message",
    [
        ("Chest", "World", pin.SE3.Identity(), "cannot add frame 'Chest': it already exists"),
        ("World", "Pelvis", pin.SE3.Identity(), "cannot add frame 'World': it already exists"),
        ("Camera", "Head", pin.SE3.Identity(), "cannot add frame 'Camera' under 'Head'"),
        ("Camera", "Chest", nan_translation(), "frame 'Camera': transform has non-finite"),
        ("Camera", "Chest", inf_rotation(), "frame 'Camera': transform has non-finite"),
        ("Camera", "Chest", scaled_rotation(), "not a proper rotation"),
        ("Camera", "Chest", mirrored_rotation(), "not a proper rotation"),
        ("", "Chest", pin.SE3.Identity(), "non-empty string"),
    ],
)
def test_rejected_add_raises_and_changes_nothing(
    robot_tree: ReferenceFrameTree, name: str, parent: str, transform: pin.SE3, message: str
) -> None:
    before = snapshot(robot_tree)
    with pytest.raises(FrameError, match=message):
        robot_tree.add(name, parent, transform)
    assert snapshot(robot_tree) == before


def test_add_rejects_a_non_se3_transform(robot_tree: ReferenceFrameTree) -> None:
    before = snapshot(robot_tree)
    with pytest.raises(TypeError, match="expected a pin.SE3"):
        robot_tree.add("Camera", "Chest", np.eye(4))  # type: ignore[arg-type]
    assert snapshot(robot_tree) == before


@pytest.mark.parametrize(
    "name, transform, message",
    [
        ("Chest", nan_translation(), "cannot update frame 'Chest': transform has non-finite"),
        ("Chest", scaled_rotation(), "not a proper rotation"),
        ("World", Pose3D(x=1.0).to_se3(), "root frame 'World' is fixed"),
    ],
)
def test_rejected_update_raises_and_changes_nothing(
    robot_tree: ReferenceFrameTree, name: str, transform: pin.SE3, message: str
) -> None:
    before = snapshot(robot_tree)
    with pytest.raises(FrameError, match=message):
        robot_tree.update(name, transform)
    assert snapshot(robot_tree) == before


def test_remove_refuses_a_frame_with_children(robot_tree: ReferenceFrameTree) -> None:
    before = snapshot(robot_tree)
    with pytest.raises(FrameError, match=r"'Pelvis': it has children \(Chest\).*recursive=True"):
        robot_tree.remove("Pelvis")
    assert snapshot(robot_tree) == before


def test_remove_recursive_removes_the_whole_subtree(robot_tree: ReferenceFrameTree) -> None:
    removed = robot_tree.remove("Pelvis", recursive=True)
    assert removed == ("LeftHand", "Chest", "Pelvis")
    assert robot_tree.names() == ("World", "door_panel")
    assert robot_tree.children_of("World") == ("door_panel",)


def test_remove_leaf_then_add_it_again(robot_tree: ReferenceFrameTree) -> None:
    assert robot_tree.remove("LeftHand") == ("LeftHand",)
    assert robot_tree.children_of("Chest") == ()
    robot_tree.add("LeftHand", "door_panel", pin.SE3.Identity())
    assert robot_tree.parent_of("LeftHand") == "door_panel"


def test_world_cannot_be_removed(robot_tree: ReferenceFrameTree) -> None:
    before = snapshot(robot_tree)
    with pytest.raises(FrameError, match="cannot remove the world frame 'World'"):
        robot_tree.remove("World", recursive=True)
    assert snapshot(robot_tree) == before


def test_express_rejects_a_non_finite_pose(robot_tree: ReferenceFrameTree) -> None:
    with pytest.raises(FrameError, match="non-finite"):
        robot_tree.express(nan_translation(), "Chest", "World")


def test_resolve_rejects_a_non_pose(robot_tree: ReferenceFrameTree) -> None:
    with pytest.raises(TypeError, match="Pose3D"):
        robot_tree.resolve(pin.SE3.Identity(), "Chest")  # type: ignore[arg-type]


def test_root_frame_must_be_identity() -> None:
    with pytest.raises(FrameError, match="root frame 'Base'"):
        ReferenceFrame("Base", None, Pose3D(z=1.0).to_se3())


def test_frame_cannot_be_its_own_parent() -> None:
    with pytest.raises(FrameError, match="its own parent"):
        ReferenceFrame("Loop", "Loop")
