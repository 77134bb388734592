"""The widget table has one widget per registered node type, in the file its stem names."""

from __future__ import annotations

from pathlib import Path

import pytest
from operator_ui.widgets.widget_table import WIDGETS, widget_for

from behaviors.errors import BehaviorDefinitionError
from behaviors.registry.node_registry import node_types

OPERATOR = Path(__file__).resolve().parents[3] / "operator"


def test_every_node_type_has_a_widget_in_its_group_folder_named_by_its_stem() -> None:
    assert set(WIDGETS) == {row.json_type for row in node_types()}
    for row in node_types():
        widget = WIDGETS[row.json_type]
        group = row.definition_class.__module__.split(".")[2]
        stem = row.definition_class.stem
        assert widget.__module__ == f"operator_ui.{group}.{stem}_widget", row.json_type
        assert (OPERATOR / group / f"{stem}_widget.py").is_file()


def test_an_unknown_type_gets_the_registry_error() -> None:
    with pytest.raises(BehaviorDefinitionError, match="did you mean 'WaitActionDefinition'"):
        widget_for("WaitActonDefinition")
