"""Load behavior files into definition trees, checking everything and reporting where."""

from __future__ import annotations

import difflib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from behaviors.errors import BehaviorDefinitionError
from behaviors.fields.field_spec import FieldSpec
from behaviors.fields.modification_stamper import UNREPLICATED, ModificationStamper
from behaviors.io.behavior_library import BehaviorLibrary
from behaviors.io.load_problem import BehaviorFileError, LoadProblem
from behaviors.nodes.base.action_node_definition import BEGINNING, PREVIOUS
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.registry.node_registry import by_json_type
from behaviors.tree.node_references import NEXT, execute_after_candidates, resolve_goto
from behaviors.values.value_error import InvalidValueError

FILE_KEY = "file"
STRUCTURE_KEYS = ("type", "name", "notes", "children")


@dataclass
class LoadedBehavior:
    """A loaded tree and what was noticed on the way.

    Attributes:
        root: the root definition; subtrees from file references carry their ``file_reference``.
        warnings: problems that did not stop the load (missing fields took their defaults).
        files: every file read, the root's first.
    """

    root: NodeDefinition
    warnings: list[LoadProblem] = field(default_factory=list)
    files: list[str] = field(default_factory=list)


class _DuplicateKeyError(ValueError):
    pass


def _reject_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    result: dict[str, Any] = {}
    for key, value in pairs:
        if key in result:
            raise _DuplicateKeyError(key)
        result[key] = value
    return result


class BehaviorFileLoader:
    """Reads behavior files (and the files they reference) into definitions.

    Every problem is collected with its file and JSON path; if any is an error, ``load`` raises
    ``BehaviorFileError`` with all of them and returns nothing, so a bad file never half-loads.

    Args:
        library: resolves FILE arguments and file references.
        stamper: the replica the new definitions belong to.
    """

    def __init__(
        self, library: BehaviorLibrary | None = None, stamper: ModificationStamper = UNREPLICATED
    ) -> None:
        self.library = library or BehaviorLibrary()
        self.stamper = stamper

    def load(self, name: str) -> LoadedBehavior:
        """Load a library name or a path; raise BehaviorFileError with every problem found."""
        self._problems: list[LoadProblem] = []
        self._files: list[str] = []
        self._origin: dict[int, tuple[str, str]] = {}
        path = self.library.resolve(name)
        label = self.library.library_name(path) or name
        root = self._load_file(path, label, ())
        if root is not None:
            self._check_root_name(root, path, label)
            self._check_references(root)
        errors = [problem for problem in self._problems if problem.is_error]
        if errors or root is None:
            raise BehaviorFileError(errors)
        return LoadedBehavior(root, self._problems, self._files)

    def _problem(self, file: str, path: str, reason: str, is_error: bool = True) -> None:
        self._problems.append(LoadProblem(file, path, reason, is_error))

    def _load_file(self, path: Path, label: str, stack: tuple[str, ...]) -> NodeDefinition | None:
        self._files.append(label)
        try:
            text = path.read_text(encoding="utf-8")
        except FileNotFoundError:
            self._problem(label, "$", f"no such file (library root: {self.library.root})")
            return None
        except (OSError, UnicodeDecodeError) as error:
            self._problem(label, "$", f"cannot read the file: {error}")
            return None
        try:
            raw = json.loads(text, object_pairs_hook=_reject_duplicates, parse_constant=float)
        except _DuplicateKeyError as error:
            self._problem(label, "$", f"key '{error}' appears twice in one object; keep one")
            return None
        except json.JSONDecodeError as error:
            cut_off = error.pos >= len(text.rstrip()) or error.msg.startswith("Unterminated")
            where = "truncated" if cut_off else "invalid"
            self._problem(
                label, "$", f"{where} JSON at line {error.lineno} column {error.colno}: {error.msg}"
            )
            return None
        return self._node(raw, label, "$", (*stack, label))

    def _node(
        self, raw: Any, file: str, path: str, stack: tuple[str, ...]
    ) -> NodeDefinition | None:
        if not isinstance(raw, dict):
            self._problem(file, path, 'expected a node object with a "type"')
            return None
        if FILE_KEY in raw:
            return self._reference(raw, file, path, stack)
        json_type = raw.get("type")
        if not isinstance(json_type, str):
            self._problem(
                file, path, 'missing "type" (a node type such as "ActionSequenceDefinition")'
            )
            return None
        try:
            row = by_json_type(json_type)
        except BehaviorDefinitionError as error:
            self._problem(file, f"{path}.type", str(error))
            return None
        cls = row.definition_class
        definition = cls(self.stamper)
        self._origin[id(definition)] = (file, path)
        known = list(dict.fromkeys([*STRUCTURE_KEYS, *(spec.json_name for spec in cls.specs)]))
        for key in raw:
            if key not in known:
                close = difflib.get_close_matches(key, known, n=1)
                hint = f"did you mean '{close[0]}'?" if close else f"known: {', '.join(known)}"
                self._problem(
                    file, f"{path}.{key}", f"unknown field '{key}' of {json_type}; {hint}"
                )
        for spec in cls.specs:
            if spec.json_name not in raw:
                self._problem(
                    file,
                    f"{path}.{spec.json_name}",
                    f"missing field; using the default {_json_text(spec)}",
                    is_error=False,
                )
                continue
            try:
                definition.fields[spec.json_name].value = spec.value_type.from_json(
                    raw[spec.json_name]
                )
            except InvalidValueError as error:
                self._problem(file, f"{path}.{spec.json_name}{error.path}", error.reason)
        children = raw.get("children", [])
        if not isinstance(children, list):
            self._problem(file, f"{path}.children", "expected a list of nodes")
            return definition
        if cls.is_leaf and children:
            self._problem(
                file,
                f"{path}.children",
                f"a {json_type} is a leaf and has no children; move them to a sequence",
            )
        for index, raw_child in enumerate(children):
            child = self._node(raw_child, file, f"{path}.children[{index}]", stack)
            if child is not None:
                definition.children.append(child)
        return definition

    def _reference(
        self, raw: dict[str, Any], file: str, path: str, stack: tuple[str, ...]
    ) -> NodeDefinition | None:
        name = raw[FILE_KEY]
        extra = [key for key in raw if key != FILE_KEY]
        if extra:
            self._problem(
                file,
                f"{path}.{extra[0]}",
                'a file reference has only "file"; the referenced file holds the node\'s fields',
            )
        if not isinstance(name, str):
            self._problem(file, f"{path}.{FILE_KEY}", "expected a library file name")
            return None
        if name in stack:
            cycle = " -> ".join([*stack[stack.index(name) :], name])
            self._problem(file, f"{path}.{FILE_KEY}", f"file references form a cycle: {cycle}")
            return None
        target = self.library.root / name
        if not target.is_file():
            self._problem(
                file,
                f"{path}.{FILE_KEY}",
                f"referenced file '{name}' does not exist under {self.library.root}",
            )
            return None
        subtree = self._load_file(target, name, stack)
        if subtree is not None:
            subtree.file_reference = name
        return subtree

    def _check_root_name(self, root: NodeDefinition, path: Path, label: str) -> None:
        library_name = self.library.library_name(path)
        if library_name is not None and root.name != library_name:
            self._problem(
                label,
                "$.name",
                f"a file's root is named by its library path; "
                f"'{root.name}' should be '{library_name}'",
                is_error=False,
            )

    def _check_references(self, root: NodeDefinition) -> None:
        names = sorted({str(node.name) for node in root.walk()})
        for node in root.walk():
            file, path = self._origin.get(id(node), ("?", "$"))
            if node.is_leaf:
                after = str(node.execute_after_action)  # type: ignore[attr-defined]
                if after not in (PREVIOUS, BEGINNING) and not any(
                    candidate.name == after for candidate in execute_after_candidates(root, node)
                ):
                    self._problem(
                        file,
                        f"{path}.executeAfterAction",
                        _dangling(
                            after,
                            names,
                            "a node before this leaf or an ancestor of it, "
                            f"'{PREVIOUS}' or '{BEGINNING}'",
                        ),
                    )
            goto = node.fields.get("nodeToGoto")
            if goto is not None and goto.value != NEXT and resolve_goto(root, goto.value) is None:
                self._problem(
                    file,
                    f"{path}.nodeToGoto",
                    _dangling(str(goto.value), names, f"a node of this tree or '{NEXT}'"),
                )


def _json_text(spec: FieldSpec) -> str:
    return json.dumps(spec.value_type.to_json(spec.default))


def _dangling(name: str, names: list[str], expected: str) -> str:
    close = difflib.get_close_matches(name, names, n=1)
    hint = f"; did you mean '{close[0]}'?" if close else ""
    return f"no node named '{name}' to refer to; expected {expected}{hint}"
