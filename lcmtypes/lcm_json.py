"""LCM types as JSON: a JSON Schema per type read from its .lcm file, and messages as JSON.

The schema comes from the ``.lcm`` source (so each field's trailing comment becomes its
``description``), and messages are converted with the same structure: numbers, strings,
booleans, nested objects, arrays per dimension; a one-dimensional ``byte`` array is one base64
string (``contentEncoding: base64``), as Foxglove reads binary data in JSON. Non-finite floats,
which JSON cannot hold, become null.
"""

from __future__ import annotations

import base64
import importlib
import math
import re
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

from lcmtypes.build import PACKAGE, PACKAGE_DIR, BuildError, lcm_sources

_INTEGERS = {"int8_t", "int16_t", "int32_t", "int64_t", "byte"}
_FLOATS = {"float", "double"}
_FIELD = re.compile(
    r"^\s*(?P<type>[A-Za-z_][\w.]*)\s+(?P<name>\w+)(?P<dims>(?:\s*\[\s*\w+\s*\])*)\s*;"
    r"\s*(?://\s*(?P<comment>.*))?$"
)
_STRUCT = re.compile(r"^\s*struct\s+(\w+)")
_COMMENT_ONLY = re.compile(r"^\s*//\s?(.*)$")


@dataclass(frozen=True)
class LcmField:
    """One field of an LCM struct as the .lcm file declares it."""

    type_name: str  # primitive, or the struct's short name
    name: str
    dimensions: tuple[str, ...]  # each a size field's name or a number; () for a scalar
    description: str


@dataclass(frozen=True)
class LcmStruct:
    """An LCM struct: its name, the comment above it, and its fields."""

    name: str
    description: str
    fields: tuple[LcmField, ...]


def parse_lcm(path: Path) -> LcmStruct:
    """The struct of one .lcm file; BuildError naming the file and line for what it cannot read."""
    lines = path.read_text(encoding="utf-8").splitlines()
    header: list[str] = []
    name = None
    fields: list[LcmField] = []
    last: LcmField | None = None
    in_body = False
    for number, line in enumerate(lines, 1):
        stripped = line.strip()
        comment = _COMMENT_ONLY.match(line)
        if not in_body:
            if comment:
                header.append(comment[1])
            elif (struct := _STRUCT.match(line)) is not None:
                name = struct[1]
            elif stripped == "{" and name is not None:
                in_body = True
            continue
        if stripped == "}":
            break
        if not stripped or stripped.startswith("const "):
            last = None
            continue
        if comment:
            if last is not None:  # a comment continued on the next lines
                last = fields[-1] = LcmField(
                    last.type_name, last.name, last.dimensions, f"{last.description} {comment[1]}"
                )
            continue
        match = _FIELD.match(line)
        if match is None:
            raise BuildError(f"{path.name}:{number}: cannot read this field: {stripped}")
        dims = tuple(re.findall(r"\[\s*(\w+)\s*\]", match["dims"]))
        type_name = match["type"].removeprefix(f"{PACKAGE}.")
        last = LcmField(type_name, match["name"], dims, (match["comment"] or "").strip())
        fields.append(last)
    if name is None or not in_body:
        raise BuildError(f"{path.name}: no struct found")
    return LcmStruct(name, " ".join(header), tuple(fields))


@cache
def lcm_structs(package_dir: Path = PACKAGE_DIR) -> dict[str, LcmStruct]:
    """Every struct of the package by name."""
    return {struct.name: struct for struct in map(parse_lcm, lcm_sources(package_dir))}


def json_schema(type_name: str) -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of an LCM type's JSON form; nested types inline."""
    structs = lcm_structs()
    if type_name not in structs:
        raise BuildError(f"unknown LCM type {type_name!r}; the package has {len(structs)} types")
    schema = _object_schema(structs[type_name], structs)
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = f"{PACKAGE}.{type_name}"
    return schema


def _object_schema(struct: LcmStruct, structs: dict[str, LcmStruct]) -> dict[str, Any]:
    properties = {}
    for field in struct.fields:
        schema = _value_schema(field.type_name, structs)
        if field.type_name == "byte" and len(field.dimensions) == 1:
            schema = {"type": "string", "contentEncoding": "base64"}
        else:
            for _ in field.dimensions:
                schema = {"type": "array", "items": schema}
        if field.description:
            schema = {**schema, "description": field.description}
        properties[field.name] = schema
    result: dict[str, Any] = {
        "type": "object",
        "properties": properties,
        "required": [field.name for field in struct.fields],
    }
    if struct.description:
        result["description"] = struct.description
    return result


def _value_schema(type_name: str, structs: dict[str, LcmStruct]) -> dict[str, Any]:
    if type_name in _INTEGERS:
        return {"type": "integer"}
    if type_name in _FLOATS:
        return {"type": ["number", "null"]}
    if type_name == "string":
        return {"type": "string"}
    if type_name == "boolean":
        return {"type": "boolean"}
    return _object_schema(structs[type_name], structs)


def to_json(message: Any) -> dict[str, Any]:
    """A decoded LCM message as the JSON object its ``json_schema`` describes."""
    result = {}
    for name, type_name, dims in zip(
        message.__slots__, message.__typenames__, message.__dimensions__
    ):
        value = getattr(message, name)
        depth = len(dims) if dims else 0
        if type_name == "byte" and depth == 1:
            result[name] = base64.b64encode(bytes(value)).decode("ascii")
        else:
            result[name] = _json_value(value, type_name, depth)
    return result


def _json_value(value: Any, type_name: str, depth: int) -> Any:
    if depth:
        return [_json_value(item, type_name, depth - 1) for item in value]
    if type_name in _FLOATS:
        return value if math.isfinite(value) else None
    if type_name in _INTEGERS or type_name in ("string", "boolean"):
        return value
    return to_json(value)


@cache
def types_by_fingerprint() -> dict[bytes, type]:
    """The generated classes of the package by 8-byte packed fingerprint.

    LCM's fingerprint hashes field names and types, not the struct's name, so two structs with
    the same fields share one; those are left out (the caller knows them by channel instead).
    """
    found: dict[bytes, list[type]] = {}
    for name in lcm_structs():
        cls = getattr(importlib.import_module(f"{PACKAGE}.{name}"), name)
        found.setdefault(cls._get_packed_fingerprint(), []).append(cls)
    return {fingerprint: classes[0] for fingerprint, classes in found.items() if len(classes) == 1}
