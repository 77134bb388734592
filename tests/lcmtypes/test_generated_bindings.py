"""Tests of the generated LCM bindings: freshness, round trips, decode errors, channels, Java."""

from __future__ import annotations

import importlib
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

import lcmtypes
from lcmtypes import build, channels


def _load_current_bindings() -> dict[str, type[Any]]:
    # The *_t.py modules are build outputs, not sources: in a fresh clone they may be missing or
    # stale, so bring them up to date before the tests enumerate them.
    if build.build_python(quiet=True):
        for name in [name for name in sys.modules if name.startswith("lcmtypes.")]:
            if name.endswith("_t"):
                del sys.modules[name]
        importlib.reload(lcmtypes)
    return lcmtypes.message_types()


MESSAGE_TYPES = _load_current_bindings()
TYPE_NAMES = sorted(MESSAGE_TYPES)
REPO = Path(__file__).resolve().parents[2]
# Their .lcm files belong to the behavior layer, written separately from the robot messages.
HANDWRITTEN_INIT = '"""Hand-written; lcm-gen must not replace it."""\n'


def sample(cls: type[Any], seed: int = 1) -> Any:
    """Build a ``cls`` with every field set to a non-default value derived from ``seed``."""
    message = cls()
    lengths: dict[str, int] = {}
    for dimensions in cls.__dimensions__:
        for dimension in dimensions or []:
            if isinstance(dimension, str):
                lengths.setdefault(dimension, 2 + len(lengths) % 2)
    fields = zip(cls.__slots__, cls.__typenames__, cls.__dimensions__)
    for index, (name, typename, dimensions) in enumerate(fields):
        if name in lengths:
            setattr(message, name, lengths[name])
            continue
        shape = [lengths[d] if isinstance(d, str) else d for d in dimensions or []]
        setattr(message, name, _sample_array(typename, shape, seed + 7 * index))
    return message


def _sample_array(typename: str, shape: list[int], seed: int) -> Any:
    if not shape:
        return _sample_scalar(typename, seed)
    if typename == "byte" and len(shape) == 1:
        return bytes((seed + k) % 256 for k in range(shape[0]))
    return [_sample_array(typename, shape[1:], seed + 13 * k) for k in range(shape[0])]


def _sample_scalar(typename: str, seed: int) -> Any:
    sign = -1 if seed % 2 else 1
    if typename in ("double", "float"):
        return sign * 0.25 * (seed % 97 + 1)  # exact in float32 too
    if typename == "boolean":
        return True
    if typename == "string":
        return f"name-{seed}-é"  # non-ASCII: checks the UTF-8 path
    if typename == "byte":
        return seed % 255 + 1
    if typename == "int8_t":
        return sign * (seed % 100 + 1)
    if typename == "int16_t":
        return sign * (seed * 101 % 30000 + 1)
    if typename == "int32_t":
        return sign * (seed * 100003 % 2_000_000_000 + 1)
    if typename == "int64_t":
        return sign * (seed * 10**12 + 3)
    package, _, name = typename.partition(".")
    assert package == "lcmtypes", f"type {typename} is outside package lcmtypes"
    return sample(MESSAGE_TYPES[name], seed + 1)


def plain(value: Any) -> Any:
    """Turn a message into nested dicts and lists, so that equality compares field values."""
    if hasattr(value, "__slots__") and hasattr(value, "__typenames__"):
        return {name: plain(getattr(value, name)) for name in value.__slots__}
    if isinstance(value, (list, tuple)):
        return [plain(item) for item in value]
    return value


@pytest.fixture
def package_copy(tmp_path: Path) -> Path:
    """A copy of the lcmtypes sources, with a hand-written __init__.py, to build into."""
    copy = tmp_path / "lcmtypes"
    copy.mkdir()
    for source in build.lcm_sources():
        shutil.copy2(source, copy)
    (copy / "__init__.py").write_text(HANDWRITTEN_INIT)
    return copy


def test_installed_bindings_match_lcm_sources() -> None:
    assert build.check() == []
    assert len(MESSAGE_TYPES) >= len(build.lcm_sources())


def test_check_command_passes_and_rebuild_prints_nothing_when_nothing_changed() -> None:
    check = subprocess.run(
        [sys.executable, "-m", "lcmtypes.build", "--check"],
        cwd=REPO,
        capture_output=True,
        text=True,
    )
    assert check.returncode == 0, check.stderr
    rebuild = subprocess.run(
        [sys.executable, "-m", "lcmtypes.build"], cwd=REPO, capture_output=True, text=True
    )
    assert (rebuild.returncode, rebuild.stdout, rebuild.stderr) == (0, "", "")


def test_second_build_does_nothing_and_prints_nothing(
    package_copy: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert build.build_python(package_copy) is True
    assert "Python modules" in capsys.readouterr().out
    assert build.build_python(package_copy) is False
    assert capsys.readouterr() == ("", "")
    assert (package_copy / build.STAMP_NAME).is_file()


def test_check_names_differing_missing_and_orphan_modules(package_copy: Path) -> None:
    build.build_python(package_copy, quiet=True)
    (package_copy / "heartbeat_t.py").write_text("# edited by hand\n")
    (package_copy / "pose3d_t.py").unlink()
    (package_copy / "ghost_t.py").write_text("# its .lcm file was deleted\n")

    stale = build.check(package_copy)

    assert stale == [
        "lcmtypes/ghost_t.py (no .lcm file defines it)",
        "lcmtypes/heartbeat_t.py (differs from the .lcm source)",
        "lcmtypes/pose3d_t.py (missing)",
    ]
    assert build.build_python(package_copy, quiet=True) is True
    assert build.check(package_copy) == []
    assert not (package_copy / "ghost_t.py").exists()


def test_edited_lcm_source_makes_its_module_stale_until_rebuilt(package_copy: Path) -> None:
    build.build_python(package_copy, quiet=True)
    source = package_copy / "heartbeat_t.lcm"
    source.write_text(
        source.read_text().replace("string last_error;", "string last_error;\n  int32_t restarts;")
    )

    assert build.check(package_copy) == ["lcmtypes/heartbeat_t.py (differs from the .lcm source)"]
    assert build.build_python(package_copy, quiet=True) is True
    assert b"restarts" in (package_copy / "heartbeat_t.py").read_bytes()


def test_build_keeps_the_hand_written_init(package_copy: Path) -> None:
    build.build_python(package_copy, quiet=True)
    assert (package_copy / "__init__.py").read_text() == HANDWRITTEN_INIT


def test_struct_outside_the_package_is_rejected(package_copy: Path) -> None:
    (package_copy / "stray_t.lcm").write_text("struct stray_t { int64_t utime; }\n")
    with pytest.raises(build.BuildError, match="must declare 'package lcmtypes;'"):
        build.build_python(package_copy, quiet=True)


def test_nested_types_resolve_to_classes_on_the_package() -> None:
    # Generated code writes lcmtypes.vector3d_t(): that name must be the class, not its module.
    pose = lcmtypes.pose3d_t()
    assert isinstance(pose.position, lcmtypes.vector3d_t)
    assert isinstance(pose.orientation, lcmtypes.quaternion_t)
    from lcmtypes import heartbeat_t

    assert heartbeat_t is MESSAGE_TYPES["heartbeat_t"]
    assert set(TYPE_NAMES) <= set(lcmtypes.__all__)


def test_unknown_type_name_lists_the_known_ones() -> None:
    with pytest.raises(AttributeError, match="no generated message type 'hartbeat_t'.*heartbeat_t"):
        _ = lcmtypes.hartbeat_t


@pytest.mark.parametrize("name", TYPE_NAMES)
def test_round_trip_keeps_every_field(name: str) -> None:
    cls = MESSAGE_TYPES[name]
    message = sample(cls)
    assert plain(message) != plain(cls()), "the sample must differ from the defaults"

    data = message.encode()
    decoded = lcmtypes.decode(cls, data)

    assert plain(decoded) == plain(message)
    assert decoded.encode() == data
    assert plain(cls.decode(data)) == plain(message)


@pytest.mark.parametrize("channel", sorted(channels.CHANNEL_TYPES))
def test_channel_message_fingerprint_is_unique(channel: str) -> None:
    # LCM hashes field names and types, not the struct name: a struct with the same fields would
    # decode this channel's bytes without complaint, and lcm-spy could show the wrong type.
    name = channels.CHANNEL_TYPES[channel]
    fingerprint = MESSAGE_TYPES[name]._get_packed_fingerprint()
    assert lcmtypes.types_of_fingerprint(fingerprint) == [name]


@pytest.mark.parametrize("name", TYPE_NAMES)
def test_truncated_buffer_raises_decode_error(name: str) -> None:
    cls = MESSAGE_TYPES[name]
    data = sample(cls).encode()
    for cut in (len(data) - 1, len(data) // 2, 4):
        with pytest.raises(lcmtypes.DecodeError, match=f"^{name}: (truncated|.*shorter)"):
            lcmtypes.decode(cls, data[:cut])


@pytest.mark.parametrize("name", TYPE_NAMES)
def test_foreign_message_raises_decode_error_naming_its_type(name: str) -> None:
    cls = MESSAGE_TYPES[name]
    fingerprint = cls._get_packed_fingerprint()
    start = TYPE_NAMES.index(name)
    other = next(
        candidate
        for candidate in TYPE_NAMES[start + 1 :] + TYPE_NAMES[:start]
        if MESSAGE_TYPES[candidate]._get_packed_fingerprint() != fingerprint
    )
    data = sample(MESSAGE_TYPES[other]).encode()

    with pytest.raises(ValueError, match="Decode error"):
        cls.decode(data)  # what the generated code does: a bare ValueError
    with pytest.raises(lcmtypes.DecodeError, match=rf"^{name}: got a (\w+ or )*{other}\b"):
        lcmtypes.decode(cls, data)


def test_trailing_bytes_and_unknown_fingerprints_raise_decode_error() -> None:
    cls = MESSAGE_TYPES["heartbeat_t"]
    data = sample(cls).encode()
    with pytest.raises(lcmtypes.DecodeError, match="3 trailing bytes"):
        lcmtypes.decode(cls, data + b"\0\0\0")
    with pytest.raises(lcmtypes.DecodeError, match="unknown fingerprint 0x0000000000000000"):
        lcmtypes.decode(cls, bytes(8) + data[8:])
    assert issubclass(lcmtypes.DecodeError, ValueError)


@pytest.mark.parametrize("channel", sorted(channels.CHANNEL_TYPES))
def test_channel_names_an_existing_type(channel: str) -> None:
    type_name = channels.CHANNEL_TYPES[channel]
    assert type_name in MESSAGE_TYPES, f"{channel} names {type_name}; known: {TYPE_NAMES}"


def test_every_channel_constant_is_mapped_and_named_after_itself() -> None:
    constants = {
        name: value
        for name, value in vars(channels).items()
        if name.isupper() and isinstance(value, str) and not name.startswith("DEFAULT_")
    }
    assert constants == {channel: channel for channel in channels.CHANNEL_TYPES}


@pytest.mark.parametrize("channel", sorted(channels.CHANNEL_TYPES))
def test_channel_messages_start_with_utime(channel: str) -> None:
    cls = MESSAGE_TYPES[channels.CHANNEL_TYPES[channel]]
    assert (cls.__slots__[0], cls.__typenames__[0]) == ("utime", "int64_t")


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("javac") is None, reason="javac not installed (no JDK)")
def test_java_build_makes_a_jar_with_a_class_for_every_type(package_copy: Path) -> None:
    assert build.build_java(package_copy, quiet=True) is True

    classes = build.jar_class_names(package_copy / build.JAR_RELATIVE_PATH)

    expected = {f"lcmtypes.{name}" for name in MESSAGE_TYPES}
    assert {f"lcmtypes.{source.stem}" for source in build.lcm_sources(package_copy)} <= expected
    assert expected - classes == set()
    assert build.build_java(package_copy, quiet=True) is False
    build.build_python(package_copy, quiet=True)
    assert build.check(package_copy, java=True) == []
