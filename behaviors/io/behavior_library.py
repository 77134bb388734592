"""Where behavior files live and how a FILE argument names one."""

from __future__ import annotations

from pathlib import Path

DEFAULT_LIBRARY = Path(__file__).resolve().parent.parent / "library"


class BehaviorLibrary:
    """A folder of behavior files; file references inside behaviors resolve against it.

    Args:
        root: the library folder (``behaviors/library`` by default).
    """

    def __init__(self, root: Path | str | None = None) -> None:
        self.root = Path(root).resolve() if root is not None else DEFAULT_LIBRARY

    def resolve(self, name: str) -> Path:
        """The path of a library name such as ``door/DoorTraversal.json``, or of an existing file.

        A name that exists under the library root wins over a path relative to the current folder.
        """
        in_library = self.root / name
        if in_library.is_file():
            return in_library
        return Path(name)

    def library_name(self, path: Path) -> str | None:
        """The library name of a path inside the library, or None for files outside it."""
        try:
            return path.resolve().relative_to(self.root).as_posix()
        except ValueError:
            return None

    def files(self) -> list[str]:
        """Library names of every behavior file in the library, sorted."""
        return sorted(path.relative_to(self.root).as_posix() for path in self.root.rglob("*.json"))
