"""One problem found in a behavior file, and the error that carries them."""

from __future__ import annotations

from dataclasses import dataclass

from behaviors.errors import StackError


@dataclass(frozen=True)
class LoadProblem:
    """A problem at one place in one file.

    Attributes:
        file: the file, as the user named it or as its library path.
        path: JSON path of the offending value, e.g. ``$.children[0].pitchInDegrees``.
        reason: what is wrong, and how to fix it.
        is_error: False for warnings (a missing field that took its default).
    """

    file: str
    path: str
    reason: str
    is_error: bool = True

    def __str__(self) -> str:
        kind = "error" if self.is_error else "warning"
        return f"{self.file}: {self.path}: {kind}: {self.reason}"


class BehaviorFileError(StackError):
    """A behavior file could not be loaded or saved; nothing was changed."""

    def __init__(self, problems: list[LoadProblem]) -> None:
        super().__init__("\n".join(str(problem) for problem in problems))
        self.problems = problems
