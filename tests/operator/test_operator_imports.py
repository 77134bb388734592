"""The operator app imports of the robot only its model and command API (DESIGN §3)."""

from __future__ import annotations

import ast
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
ALLOWED = ("robot.model", "robot.command_api")
"""The robot packages DESIGN §3 lets the operator use: the description and MJCF for the twin,
the command API's builders (and footstep planner) for teleoperation and previews."""


def robot_imports(source: str, filename: str) -> list[tuple[int, str]]:
    """Every ``robot`` module a source imports, at any depth (function-level imports too)."""
    found = []
    for node in ast.walk(ast.parse(source, filename)):
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            if node.module == "robot":
                found += [(node.lineno, f"robot.{alias.name}") for alias in node.names]
            else:
                found.append((node.lineno, node.module))
    return sorted(
        (line, name) for line, name in found if name == "robot" or name.startswith("robot.")
    )


def allowed(module: str) -> bool:
    return any(module == prefix or module.startswith(prefix + ".") for prefix in ALLOWED)


def violations(files: list[Path], root: Path = REPO) -> list[str]:
    """Robot imports outside ``ALLOWED`` in these files and, following the allowed modules
    they import (files under ``root``), in everything those import in turn: the allowed
    packages may drag no process code in."""
    problems = []
    seen: set[Path] = set()
    queue = list(files)
    while queue:
        path = queue.pop()
        if path in seen:
            continue
        seen.add(path)
        for line, module in robot_imports(path.read_text(), str(path)):
            if not allowed(module):
                problems.append(f"{path.relative_to(root)}:{line} imports {module}")
                continue
            target = root.joinpath(*module.split("."))
            target = target / "__init__.py" if target.is_dir() else target.with_suffix(".py")
            if target.exists():
                queue.append(target)
    return sorted(problems)


def test_operator_app_imports_only_the_robot_model_and_command_api() -> None:
    files = sorted((REPO / "operator").rglob("*.py"))
    assert len(files) > 50  # the walk found the app
    assert violations(files) == []


def test_imports_are_found_at_any_depth_and_in_every_form() -> None:
    source = (
        "import os, robot.model\n"
        "from robot import command_api, behavior\n"
        "from behaviors.frames import Pose3D\n"
        "def f():\n"
        "    from robot.state.robot_frames import RobotFrames\n"
    )
    assert robot_imports(source, "x.py") == [
        (1, "robot.model"),
        (2, "robot.behavior"),
        (2, "robot.command_api"),
        (5, "robot.state.robot_frames"),
    ]


def test_a_process_import_is_a_violation_also_through_an_allowed_module(tmp_path: Path) -> None:
    (tmp_path / "robot" / "model").mkdir(parents=True)
    (tmp_path / "robot" / "model" / "__init__.py").write_text("")
    (tmp_path / "robot" / "model" / "leaky.py").write_text(
        "from robot.behavior.motion.walk_plan import plan_walk\n"
    )
    (tmp_path / "operator").mkdir()
    app = tmp_path / "operator" / "panel.py"
    app.write_text(
        "from robot.model.leaky import plan_walk\n"
        "from robot.process.heartbeat_publisher import HeartbeatPublisher\n"
    )
    assert violations([app], tmp_path) == [
        "operator/panel.py:2 imports robot.process.heartbeat_publisher",
        "robot/model/leaky.py:1 imports robot.behavior.motion.walk_plan",
    ]
