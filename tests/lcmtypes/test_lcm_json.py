"""Tests of LCM types as JSON: the .lcm reader agrees with lcm-gen, messages fit their schemas."""

from __future__ import annotations

import base64
import importlib

import pytest

from lcmtypes import camera_image_t, footstep_list_t, footstep_t
from lcmtypes.lcm_json import json_schema, lcm_structs, to_json, types_by_fingerprint

jsonschema = pytest.importorskip("jsonschema", reason="jsonschema validates the generated schemas")


def generated(name: str) -> type:
    return getattr(importlib.import_module(f"lcmtypes.{name}"), name)


@pytest.mark.parametrize("name", sorted(lcm_structs()))
def test_the_lcm_reader_sees_the_fields_lcm_gen_generated(name: str) -> None:
    cls = generated(name)
    struct = lcm_structs()[name]
    assert [field.name for field in struct.fields] == list(cls.__slots__)
    assert [
        field.type_name if field.type_name in cls.__typenames__ else f"lcmtypes.{field.type_name}"
        for field in struct.fields
    ] == list(cls.__typenames__)
    assert [list(field.dimensions) or None for field in struct.fields] == [
        [str(d) for d in dims] if dims else None for dims in cls.__dimensions__
    ]


@pytest.mark.parametrize("name", sorted(lcm_structs()))
def test_every_type_in_json_fits_its_schema(name: str) -> None:
    message = generated(name)()
    jsonschema.Draft202012Validator(json_schema(name)).validate(to_json(message))


def test_nested_arrays_bytes_and_comments_come_through() -> None:
    image = camera_image_t()
    image.data = b"\x00\x01\xff"
    image.data_size = 3
    steps = footstep_list_t()
    steps.footsteps = [footstep_t(), footstep_t()]
    steps.num_footsteps = 2
    steps.footsteps[1].sole_pose.position.x = float("nan")

    assert base64.b64decode(to_json(image)["data"]) == b"\x00\x01\xff"
    assert to_json(steps)["footsteps"][1]["sole_pose"]["position"]["x"] is None  # NaN: not JSON
    schema = json_schema("camera_image_t")
    assert schema["properties"]["data"] == {"type": "string", "contentEncoding": "base64"}
    assert schema["properties"]["width"]["description"] == "[px]"
    assert "matching depth_image_t" in schema["description"]
    jsonschema.Draft202012Validator(json_schema("footstep_list_t")).validate(to_json(steps))


def test_fingerprints_name_every_type_but_those_with_identical_fields() -> None:
    classes = types_by_fingerprint()
    assert classes[camera_image_t._get_packed_fingerprint()] is camera_image_t
    assert len(classes) >= len(lcm_structs()) - 2
