"""The tree of named reference frames, rooted at the world, with transforms between any two."""

from __future__ import annotations

import pinocchio as pin

from behaviors.frames.frame_errors import FrameError, UnknownFrameError
from behaviors.frames.pose3d import Pose3D
from behaviors.frames.reference_frame import ReferenceFrame, check_transform

WORLD_FRAME_NAME = "World"


class ReferenceFrameTree:
    """Named frames (robot links, camera, scene objects) under one world root.

    Transform convention: ``transform(a, b)`` maps coordinates expressed in frame ``a`` into frame
    ``b``; it is the pose of ``a`` in ``b`` (``transform_a_to_b``). It is composed through the
    lowest common ancestor of the two frames, not through the world, so that two frames close to
    each other but far from the origin (a hand and a door handle after a long walk) keep full
    precision.

    Every mutating method validates first and changes nothing when it raises.
    """

    def __init__(self) -> None:
        self._frames: dict[str, ReferenceFrame] = {
            WORLD_FRAME_NAME: ReferenceFrame(WORLD_FRAME_NAME, None)
        }
        self._children: dict[str, list[str]] = {WORLD_FRAME_NAME: []}

    @property
    def world_frame_name(self) -> str:
        """Name of the root frame."""
        return WORLD_FRAME_NAME

    def add(self, name: str, parent: str, transform_to_parent: pin.SE3) -> ReferenceFrame:
        """Add a frame under an existing parent.

        Args:
            name: new, unique frame name.
            parent: name of an existing frame.
            transform_to_parent: maps coordinates in the new frame into ``parent``. Copied.

        Returns:
            The new frame.

        Raises:
            FrameError: duplicate name or bad transform.
            UnknownFrameError: ``parent`` is not in the tree.
        """
        if isinstance(name, str) and name in self._frames:
            existing_parent = self._frames[name].parent_name
            raise FrameError(
                f"cannot add frame {name!r}: it already exists (parent {existing_parent!r}); "
                "use update() to move it or remove() it first"
            )
        if parent not in self._frames:
            raise UnknownFrameError(
                parent, self._frames, context=f"cannot add frame {name!r} under {parent!r}"
            )
        frame = ReferenceFrame(name, parent, transform_to_parent)
        self._frames[name] = frame
        self._children[name] = []
        self._children[parent].append(name)
        return frame

    def update(self, name: str, transform_to_parent: pin.SE3) -> None:
        """Set a frame's transform to its parent (a new robot state, a re-perceived object).

        Raises:
            UnknownFrameError: ``name`` is not in the tree.
            FrameError: ``name`` is the world or the transform is bad.
        """
        self.frame(name).transform_to_parent = transform_to_parent

    def remove(self, name: str, recursive: bool = False) -> tuple[str, ...]:
        """Remove a frame, and with ``recursive=True`` all frames below it.

        Returns:
            The removed names, deepest first.

        Raises:
            UnknownFrameError: ``name`` is not in the tree.
            FrameError: ``name`` is the world, or it has children and ``recursive`` is False.
        """
        parent = self.frame(name).parent_name
        if parent is None:
            raise FrameError(f"cannot remove the world frame {name!r}")
        children = self._children[name]
        if children and not recursive:
            raise FrameError(
                f"cannot remove frame {name!r}: it has children ({', '.join(sorted(children))}); "
                "remove them first or pass recursive=True"
            )
        removed = self._subtree_deepest_first(name)
        for removed_name in removed:
            del self._frames[removed_name]
            del self._children[removed_name]
        self._children[parent].remove(name)
        return removed

    def has(self, name: str) -> bool:
        """Whether a frame of that name is in the tree."""
        return name in self._frames

    def __contains__(self, name: object) -> bool:
        return name in self._frames

    def __len__(self) -> int:
        return len(self._frames)

    def names(self) -> tuple[str, ...]:
        """All frame names, the world included, sorted."""
        return tuple(sorted(self._frames))

    def frame(self, name: str) -> ReferenceFrame:
        """The frame of that name (live: setting its transform moves it in this tree).

        Raises:
            UnknownFrameError: ``name`` is not in the tree.
        """
        try:
            return self._frames[name]
        except (KeyError, TypeError):
            raise UnknownFrameError(name, self._frames) from None

    def parent_of(self, name: str) -> str | None:
        """Name of the frame's parent; None for the world.

        Raises:
            UnknownFrameError: ``name`` is not in the tree.
        """
        return self.frame(name).parent_name

    def children_of(self, name: str) -> tuple[str, ...]:
        """Names of the frame's direct children, in the order they were added.

        Raises:
            UnknownFrameError: ``name`` is not in the tree.
        """
        self.frame(name)
        return tuple(self._children[name])

    def transform(self, from_frame: str, to_frame: str) -> pin.SE3:
        """The transform mapping coordinates expressed in ``from_frame`` into ``to_frame``.

        Equivalently, the pose of ``from_frame`` in ``to_frame``. Composed through the lowest
        common ancestor of the two frames.

        Raises:
            UnknownFrameError: either name is not in the tree.
        """
        from_path = self._path_to_root(from_frame)
        to_path = self._path_to_root(to_frame)
        to_ancestors = set(to_path)
        common_ancestor = next(name for name in from_path if name in to_ancestors)
        transform_from_to_ancestor = self._transform_to_ancestor(from_path, common_ancestor)
        transform_to_to_ancestor = self._transform_to_ancestor(to_path, common_ancestor)
        return transform_to_to_ancestor.actInv(transform_from_to_ancestor)

    def pose_in_world(self, name: str) -> pin.SE3:
        """The pose of a frame in the world (maps its coordinates into world coordinates).

        Raises:
            UnknownFrameError: ``name`` is not in the tree.
        """
        return self.transform(name, WORLD_FRAME_NAME)

    def express(self, pose_se3: pin.SE3, in_frame: str, target_frame: str) -> pin.SE3:
        """Re-express a pose given relative to ``in_frame`` relative to ``target_frame``.

        Args:
            pose_se3: a pose relative to ``in_frame`` (maps its coordinates into ``in_frame``).
            in_frame: the frame ``pose_se3`` is relative to.
            target_frame: the frame the result is relative to.

        Raises:
            UnknownFrameError: either name is not in the tree.
            FrameError: ``pose_se3`` has non-finite numbers or a bad rotation.
        """
        check_transform(pose_se3, f"cannot express a pose from {in_frame!r} in {target_frame!r}")
        return self.transform(in_frame, target_frame) * pose_se3

    def resolve(self, pose: Pose3D, parent_frame: str) -> pin.SE3:
        """The world pose of an authored pose stored relative to ``parent_frame``.

        Behaviors store poses relative to a named frame and resolve them against the live tree
        when they trigger, so they follow the object rather than a stale world position.

        Raises:
            TypeError: ``pose`` is not a ``Pose3D``.
            UnknownFrameError: ``parent_frame`` is not in the tree.
        """
        if not isinstance(pose, Pose3D):
            raise TypeError(f"resolve expects a Pose3D, got {type(pose).__name__}")
        return self.pose_in_world(parent_frame) * pose.to_se3()

    def _path_to_root(self, name: str) -> list[str]:
        path = [self.frame(name).name]
        parent = self._frames[name].parent_name
        while parent is not None:
            path.append(parent)
            parent = self._frames[parent].parent_name
        return path

    def _transform_to_ancestor(self, path_to_root: list[str], ancestor: str) -> pin.SE3:
        transform = pin.SE3.Identity()
        for name in path_to_root:
            if name == ancestor:
                break
            transform = self._frames[name].transform_to_parent * transform
        return transform

    def _subtree_deepest_first(self, name: str) -> tuple[str, ...]:
        ordered: list[str] = []
        stack = [name]
        while stack:
            current = stack.pop()
            ordered.append(current)
            stack.extend(self._children[current])
        # Pre-order reversed puts every frame after all of its descendants.
        return tuple(reversed(ordered))
