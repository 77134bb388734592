"""bin/test's shards: pytest processes sharing a claims folder run every test exactly once."""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
FOLDERS = ("tests/behaviors/fields", "tests/behaviors/values")
FILES = [
    str(path.relative_to(REPO))
    for folder in FOLDERS
    for path in sorted((REPO / folder).glob("test_*.py"))
]


def start(tmp_path: Path, name: str, claims: Path | None) -> subprocess.Popen[bytes]:
    env = {key: value for key, value in os.environ.items() if key != "HUMANOID_TEST_CLAIMS"}
    if claims is not None:
        env["HUMANOID_TEST_CLAIMS"] = str(claims)
    return subprocess.Popen(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *FILES,
         f"--junit-xml={tmp_path / f'{name}.xml'}", f"--basetemp={tmp_path / f'tmp-{name}'}"],
        cwd=REPO, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )  # fmt: skip


def finish(*shards: subprocess.Popen[bytes]) -> list[int]:
    try:
        return [shard.wait(300) for shard in shards]
    finally:
        for shard in shards:
            if shard.poll() is None:
                shard.kill()
                shard.wait()


def ran(tmp_path: Path, name: str) -> list[str]:
    cases = ElementTree.parse(tmp_path / f"{name}.xml").getroot().iter("testcase")
    return [f"{case.get('classname')}.{case.get('name')}" for case in cases]


def claim(claims: Path, test_file: str) -> None:
    (claims / hashlib.sha256(test_file.encode()).hexdigest()[:32]).touch()


@pytest.mark.slow
def test_shards_sharing_claims_run_each_test_once_between_them(tmp_path: Path) -> None:
    assert finish(start(tmp_path, "alone", None)) == [0]
    everything = ran(tmp_path, "alone")
    assert len(FILES) > 4 and len(everything) > len(FILES)

    # another shard holds the first folder's last file: this one runs the rest of that folder,
    # then leaves that folder's fixtures for the next folder's (the teardown a skip must not miss)
    held = [name for name in FILES if name.startswith(FOLDERS[0])][-1]
    claims = tmp_path / "held"
    claims.mkdir()
    claim(claims, held)
    assert finish(start(tmp_path, "rest", claims)) == [0]
    module = held.removesuffix(".py").replace("/", ".")
    assert sorted(ran(tmp_path, "rest")) == sorted(
        case for case in everything if not case.startswith(module + ".")
    )

    claims = tmp_path / "claims"
    claims.mkdir()
    assert finish(start(tmp_path, "first", claims), start(tmp_path, "second", claims)) == [0, 0]
    first, second = ran(tmp_path, "first"), ran(tmp_path, "second")
    assert not set(first) & set(second)
    assert sorted(first + second) == sorted(everything)
    assert len(list(claims.iterdir())) == len(FILES)
