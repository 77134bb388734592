"""Imports run one way: the registry imports the node classes, never the reverse."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from behaviors.registry.node_registry import NODE_TYPES, STATE_CLASSES, _rows

REPO = Path(__file__).resolve().parents[3]
NODE_MODULES = sorted((REPO / "behaviors" / "nodes").rglob("*.py"))


def _module_file(name: str) -> Path | None:
    """The file of a project module (``behaviors.x.y``), or None for anything else."""
    path = REPO.joinpath(*name.split("."))
    if path.with_suffix(".py").is_file():
        return path.with_suffix(".py")
    if (path / "__init__.py").is_file():
        return path / "__init__.py"
    return None


def _imported(path: Path) -> set[str]:
    """Every module a file imports, at its top or inside a function, by absolute name."""
    names: set[str] = set()
    for statement in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(statement, ast.Import):
            names.update(alias.name for alias in statement.names)
        elif isinstance(statement, ast.ImportFrom) and statement.module and not statement.level:
            names.add(statement.module)
            names.update(f"{statement.module}.{alias.name}" for alias in statement.names)
    return names


def _reachable(start: Path) -> dict[str, Path]:
    """The project modules a file reaches through its imports, each with who imports it."""
    seen: dict[str, Path] = {}
    pending = [start]
    while pending:
        path = pending.pop()
        for name in _imported(path):
            target = _module_file(name)
            if target is not None and name not in seen:
                seen[name] = path
                pending.append(target)
    return seen


def test_the_graph_walk_finds_an_import_inside_a_function(tmp_path: Path) -> None:
    module = tmp_path / "late.py"
    module.write_text("def f():\n    from behaviors.registry.node_registry import NODE_TYPES\n")
    assert "behaviors.registry.node_registry" in _imported(module)


@pytest.mark.parametrize("path", NODE_MODULES, ids=lambda path: str(path.relative_to(REPO)))
def test_no_node_module_imports_the_registry_directly_or_indirectly(path: Path) -> None:
    reached = _reachable(path)
    registry = sorted(name for name in reached if name.startswith("behaviors.registry"))
    assert registry == [], (
        f"{path.relative_to(REPO)} reaches {registry[0]} through "
        f"{reached[registry[0]].relative_to(REPO)}"
    )


def test_every_node_module_was_walked() -> None:
    stems = {path.stem for path in NODE_MODULES}
    for row in NODE_TYPES:
        assert {f"{row.stem}_definition", f"{row.stem}_state"} <= stems


def test_type_bytes_and_json_types_are_unique() -> None:
    assert len({row.type_byte for row in NODE_TYPES}) == len(NODE_TYPES)
    assert len({row.json_type for row in NODE_TYPES}) == len(NODE_TYPES)
    assert all(row.type_byte > 0 for row in NODE_TYPES)


def _fake_state(json_type: str, type_byte: int) -> type:
    definition = type("FakeDefinition", (), {"json_type": json_type, "wire_type_byte": type_byte})
    return type("FakeState", (), {"definition_type": definition})


def test_a_type_byte_declared_twice_is_refused_naming_both() -> None:
    duplicate = _fake_state("RepeatedDefinition", NODE_TYPES[-1].type_byte)
    with pytest.raises(ValueError, match=f"RepeatedDefinition and {NODE_TYPES[-1].json_type}"):
        _rows((*STATE_CLASSES, duplicate))


def test_a_json_type_declared_twice_is_refused() -> None:
    duplicate = _fake_state(NODE_TYPES[0].json_type, 250)
    with pytest.raises(ValueError, match="share the json_type"):
        _rows((*STATE_CLASSES, duplicate))
