"""The behavior host's event log: leaf events, and each node's log messages once."""

from __future__ import annotations

import io
import json

import lcm

from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.registry.node_registry import by_json_type
from robot.behavior.behavior_host import BehaviorHost


def node(kind: str, name: str, *children: NodeDefinition, **fields: object) -> NodeDefinition:
    definition = by_json_type(kind + "Definition").definition_class(name=name, **fields)
    definition.children.extend(children)
    return definition


def test_a_nodes_new_log_messages_go_to_the_event_log_once_each() -> None:
    root = node("ActionSequence", "Root", node("WaitAction", "Pause", wait_duration=5.0))
    events = io.StringIO()
    host = BehaviorHost(lcm.LCM("memq://"), root, event_log=events)
    tree = host.replica.tree
    assert tree is not None
    pause = next(state for state in tree if state.name == "Pause")
    pause.log("WARN", "first", 1.0)
    host.execute(host.replica)
    host.execute(host.replica)
    pause.log("INFO", "second", 2.0)
    host.execute(host.replica)
    logged = [json.loads(line) for line in events.getvalue().splitlines()]
    assert logged == [
        {
            "time_s": 1.0,
            "event": "log",
            "path": "/Pause",
            "name": "Pause",
            "level": "WARN",
            "message": "first",
        },
        {
            "time_s": 2.0,
            "event": "log",
            "path": "/Pause",
            "name": "Pause",
            "level": "INFO",
            "message": "second",
        },
    ]
