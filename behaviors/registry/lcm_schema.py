"""The ``.lcm`` sources of node payloads and the tree message, derived from the field specs.

Run ``python -m behaviors.registry.lcm_schema`` after changing a node type's fields to rewrite
them in ``lcmtypes/``; a test fails while the committed sources and the specs disagree.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from behaviors.fields.field_holder import FieldHolder
from behaviors.registry.node_registry import NODE_TYPES
from behaviors.scene.scene_object import SceneObject
from behaviors.tree.execution_control import ExecutionControl

LCM_FOLDER = Path(__file__).resolve().parents[2] / "lcmtypes"
HEADER = (
    "// Generated from the behavior field specs by behaviors/registry/lcm_schema.py; do not edit.\n"
)

LAST_MODIFIED = [
    "int64_t number;       // modification number, 0 = never written",
    "double timestamp_s;   // time of the write in the agreed (robot) time frame [s]",
    "int64_t writer_id;    // id of the replica that wrote",
]


def _records(which: str) -> list[str]:
    """The last-modified records of a struct's bidirectional fields, ``which`` ones in order,
    as one array per part of ``last_modified_t``: the same bytes as an array of records, in
    three C-speed array reads and writes instead of one nested struct per record."""
    return [
        f"int16_t modified_length;  // the last-modified records, {which}:",
        "int64_t modified_numbers[modified_length];",
        "double modified_timestamps_s[modified_length];",
        "int64_t modified_writers[modified_length];",
    ]


def _struct(name: str, lines: list[str], doc: str) -> str:
    body = "".join(f"  {line}\n" for line in lines)
    return f"{HEADER}// {doc}\npackage lcmtypes;\n\nstruct {name}\n{{\n{body}}}\n"


def _field_lines(holder: type[FieldHolder], nested: dict[str, list[str]]) -> list[str]:
    lines = []
    for spec in holder.specs:
        nested.update(spec.value_type.nested_lcm_types())
        declarations = spec.value_type.lcm_declarations(spec.lcm_name)
        declarations[-1] += f"  // {spec.json_name}: {spec.doc}" if spec.doc else ""
        lines += declarations
    return lines


def lcm_sources() -> dict[str, str]:
    """File name -> text of every generated ``.lcm`` source."""
    nested: dict[str, list[str]] = {}
    sources = {
        "last_modified_t.lcm": _struct(
            "last_modified_t", LAST_MODIFIED, "The last-modified record of a bidirectional field."
        )
    }
    for row in NODE_TYPES:
        definition, state = row.definition_class, row.state_class
        lines = [
            "int8_t type_byte;  // the node type's registry byte",
            *_field_lines(definition, nested),
        ] + [
            *_records("one per field, in field order"),
        ]
        sources[definition.lcm_type_name() + ".lcm"] = _struct(
            definition.lcm_type_name(), lines, f"Definition of a {row.json_type}."
        )
        lines = (
            ["int64_t id;  // node id, unique across replicas"]
            + _field_lines(state, nested)
            + [f"{definition.lcm_type_name()} definition;"]
        )
        sources[state.lcm_type_name() + ".lcm"] = _struct(
            state.lcm_type_name(), lines, f"Full payload of a {row.json_type} node."
        )
    sources["execution_control_t.lcm"] = _struct(
        "execution_control_t",
        _field_lines(ExecutionControl, nested)
        + [
            *_records("one per field, in field order"),
            "int64_t manual_step_requests;    // how many manual steps this sender has requested",
            "int64_t failure_reset_requests;  // how many failure resets this sender has requested",
            "int64_t stop_requests;           // how many stops this sender has requested",
        ],
        "The root's execution fields.",
    )
    sources["scene_object_t.lcm"] = _struct(
        "scene_object_t",
        [
            "string name;  // the object's name, its frame name in the scene",
            *_field_lines(SceneObject, nested),
            *_records("one per bidirectional field, in field order"),
        ],
        "One object of the behavior scene.",
    )
    sources["behavior_scene_t.lcm"] = _struct(
        "behavior_scene_t",
        [
            "int64_t utime;              // sender's clock at publication [us]",
            "int64_t sender_id;          // replica id",
            "int8_t sender_role;         // 0 robot, 1 operator",
            "int64_t update_number;      // per sender, +1 every publication",
            "int64_t robot_id;           // the robot the sender follows (a robot: itself; 0: none)",
            "int32_t number_of_objects;",
            "scene_object_t objects[number_of_objects];",
        ],
        "One replica's behavior scene, published at 30 Hz on BEHAVIOR_SCENE.",
    )
    for name, lines in nested.items():
        sources[name + ".lcm"] = _struct(name, lines, "A nested value of behavior definitions.")
    arrays = []
    for row in NODE_TYPES:
        arrays += [
            f"int32_t {row.stem}_length;",
            f"{row.state_class.lcm_type_name()} {row.stem}[{row.stem}_length];",
        ]
    per_node = "[number_of_nodes]"
    sources["behavior_tree_t.lcm"] = _struct(
        "behavior_tree_t",
        [
            "int64_t utime;              // sender's clock at publication [us]",
            "int64_t sender_id;          // replica id",
            "int8_t sender_role;         // 0 robot, 1 operator",
            "int64_t update_number;      // per sender, +1 every publication",
            "int64_t robot_id;           // the robot the sender follows (a robot: itself; 0: none)",
            "int64_t root_id;",
            "last_modified_t root_modified;",
            "execution_control_t execution_control;",
            "boolean all_headers;  // every node of the sender is below, else only changed ones",
            "int32_t number_of_nodes;    // the sender's nodes, depth first",
            f"int64_t node_ids{per_node};",
            f"int8_t type_bytes{per_node};  // registry type byte",
            f"int64_t parent_ids{per_node};  // node location: its parent (-1: deleted)",
            f"double positions{per_node};  // its sort key among the siblings",
            f"int64_t location_modified_numbers{per_node};  // the location's record",
            f"double location_modified_timestamps_s{per_node};",
            f"int64_t location_modified_writers{per_node};",
            f"int64_t previous_parent_ids{per_node};  // where the last move took it from",
            f"double previous_positions{per_node};",
            f"int32_t content_hashes{per_node};  // hash of the definition's field records",
            f"int64_t status_versions{per_node};  // robot: +1 whenever the node's status changes",
            f"int8_t flags{per_node};  // 1: full payload below; 2: sender needs full data",
            "int32_t number_of_tombstones;  // deleted nodes, so stale copies stay deleted",
            "int64_t tombstone_ids[number_of_tombstones];",
            "int64_t tombstone_modified_numbers[number_of_tombstones];",
            "double tombstone_modified_timestamps_s[number_of_tombstones];",
            "int64_t tombstone_modified_writers[number_of_tombstones];",
            *arrays,
        ],
        "One replica's tree, published at 30 Hz on BEHAVIOR_TREE.",
    )
    return dict(sorted(sources.items()))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--folder", type=Path, default=LCM_FOLDER)
    args = parser.parse_args()
    for name, text in lcm_sources().items():
        path = args.folder / name
        if not path.is_file() or path.read_text() != text:
            path.write_text(text)
            print(f"wrote {path}")


if __name__ == "__main__":
    main()
