"""Generate the lcmtypes bindings from lcmtypes/*.lcm with lcm-gen: Python, and Java for lcm-spy."""

from __future__ import annotations

import argparse
import fcntl
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import zipfile
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any, NamedTuple

import lcm

PACKAGE = "lcmtypes"
PACKAGE_DIR = Path(__file__).resolve().parent
STAMP_NAME = ".build-stamp"
JAR_RELATIVE_PATH = Path("java") / "lcmtypes.jar"
_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.DOTALL)
_PACKAGE_DECLARATION = re.compile(rf"^\s*package\s+{PACKAGE}\s*;", re.MULTILINE)


class BuildError(RuntimeError):
    """A tool is missing or failed, or a .lcm file breaks the package's conventions."""


class LcmTools(NamedTuple):
    """The tools shipped by the lcm wheel."""

    lcm_gen: Path
    lcm_spy: Path
    lcm_jar: Path
    lcm_logger: Path
    lcm_logplayer: Path
    lcm_logplayer_gui: Path
    version: str  # what `lcm-gen --version` prints, e.g. "lcm-gen 1.5.3"


def find_lcm_tools() -> LcmTools:
    """Locate the real lcm binaries (the venv's bin/ only has Python wrappers around them)."""
    bin_dir = Path(lcm.LCM_BIN_DIR).resolve()
    lcm_gen = bin_dir / "lcm-gen"
    if not lcm_gen.is_file():
        raise BuildError(f"lcm-gen not found in {bin_dir}; is the lcm wheel installed?")
    version = _run([lcm_gen, "--version"]).strip()
    return LcmTools(
        lcm_gen=lcm_gen,
        lcm_spy=bin_dir / "lcm-spy",
        lcm_jar=bin_dir.parent / "share" / "java" / "lcm.jar",
        lcm_logger=bin_dir / "lcm-logger",
        lcm_logplayer=bin_dir / "lcm-logplayer",
        lcm_logplayer_gui=bin_dir / "lcm-logplayer-gui",
        version=version,
    )


def lcm_sources(package_dir: Path = PACKAGE_DIR) -> list[Path]:
    """Return every .lcm file of the package, sorted by name, each checked for its package."""
    sources = sorted(package_dir.glob("*.lcm"))
    if not sources:
        raise BuildError(f"no .lcm files in {package_dir}")
    for source in sources:
        # lcm-gen, given several files, silently applies the previous file's package to a file
        # that declares none, so only the source text shows the mistake.
        text = _COMMENT.sub("", source.read_text(encoding="utf-8"))
        if _PACKAGE_DECLARATION.search(text) is None:
            raise BuildError(f"{source.name} must declare 'package {PACKAGE};'")
    return sources


def source_key(sources: Sequence[Path], version: str) -> str:
    """Hash the sources, the lcm-gen version and this recipe: equal keys give equal bindings."""
    digest = hashlib.sha256()
    for name, data in [
        ("lcm-gen", version.encode()),
        ("build.py", Path(__file__).read_bytes()),
        *((path.name, path.read_bytes()) for path in sources),
    ]:
        # Length-prefixed so that moving bytes between two files changes the key.
        digest.update(f"{name}\0{len(data)}\0".encode())
        digest.update(data)
    return digest.hexdigest()


def generate_python(sources: Sequence[Path], tools: LcmTools) -> dict[str, bytes]:
    """Run lcm-gen --python into a temporary folder; return the modules by file name."""
    with tempfile.TemporaryDirectory(prefix="lcmtypes-python-") as tmp:
        out = Path(tmp)
        # No __init__.py from lcm-gen: the package's own one is hand-written.
        _run([tools.lcm_gen, "--python", "--python-no-init", "--ppath", out, *sources])
        modules: dict[str, bytes] = {}
        for path in sorted(out.rglob("*.py")):
            relative = path.relative_to(out)
            if relative.parent != Path(PACKAGE):
                raise BuildError(
                    f"struct {path.stem} is not in package {PACKAGE}; "
                    f"every .lcm file must declare 'package {PACKAGE};'"
                )
            if not path.name.endswith("_t.py"):
                raise BuildError(f"struct {path.stem} must be named *_t (LCM convention)")
            modules[path.name] = path.read_bytes()
    return modules


def installed_modules(package_dir: Path = PACKAGE_DIR) -> dict[str, bytes]:
    """Return the generated modules currently installed in the package, by file name."""
    return {path.name: path.read_bytes() for path in sorted(package_dir.glob("*_t.py"))}


def stale_modules(installed: dict[str, bytes], generated: dict[str, bytes]) -> list[str]:
    """Name each installed module that is missing, different or without a source."""
    stale = []
    for name in sorted(installed.keys() | generated.keys()):
        if name not in installed:
            stale.append(f"{PACKAGE}/{name} (missing)")
        elif name not in generated:
            stale.append(f"{PACKAGE}/{name} (no .lcm file defines it)")
        elif installed[name] != generated[name]:
            stale.append(f"{PACKAGE}/{name} (differs from the .lcm source)")
    return stale


def build_python(package_dir: Path = PACKAGE_DIR, *, quiet: bool = False) -> bool:
    """Bring the generated Python modules up to date; return whether any file changed."""
    with _locked(package_dir):
        tools = find_lcm_tools()
        sources = lcm_sources(package_dir)
        key = source_key(sources, tools.version)
        stamp = _read_stamp(package_dir)
        installed = installed_modules(package_dir)
        # The digests catch hand-edited or deleted modules that the source key cannot see.
        if stamp.get("python_key") == key and stamp.get("modules") == _digests(installed):
            return False
        generated = generate_python(sources, tools)
        changed = stale_modules(installed, generated)
        for name, data in generated.items():
            if installed.get(name) != data:
                _write_atomically(package_dir / name, data)
        for name in installed.keys() - generated.keys():
            (package_dir / name).unlink()
        stamp.update(python_key=key, modules=_digests(generated))
        _write_stamp(package_dir, stamp)
    if changed and not quiet:
        names = ": " + ", ".join(entry.split()[0] for entry in changed) if len(changed) <= 6 else ""
        print(
            f"lcmtypes: updated {len(changed)} of {len(generated)} Python modules from "
            f"{len(sources)} .lcm files ({tools.version}){names}"
        )
    return bool(changed)


def build_java(package_dir: Path = PACKAGE_DIR, *, quiet: bool = False) -> bool:
    """Bring lcmtypes/java/lcmtypes.jar up to date; return whether it was rebuilt."""
    with _locked(package_dir):
        tools = find_lcm_tools()
        sources = lcm_sources(package_dir)
        key = source_key(sources, tools.version)
        stamp = _read_stamp(package_dir)
        jar_path = package_dir / JAR_RELATIVE_PATH
        if _java_is_current(stamp, key, jar_path):
            return False
        for tool in ("javac", "jar"):
            if shutil.which(tool) is None:
                raise BuildError(
                    f"{tool} not found; install a JDK (Debian: openjdk-17-jdk-headless) "
                    "to build the Java bindings"
                )
        if not tools.lcm_jar.is_file():
            raise BuildError(f"lcm.jar not found at {tools.lcm_jar}")
        with tempfile.TemporaryDirectory(prefix="lcmtypes-java-") as tmp:
            source_dir, class_dir = Path(tmp, "src"), Path(tmp, "classes")
            built_jar = Path(tmp, "lcmtypes.jar")
            _run([tools.lcm_gen, "--java", "--jpath", source_dir, *sources])
            java_files = sorted(source_dir.rglob("*.java"))
            javac = ["javac", "-nowarn", "-encoding", "UTF-8", "-cp", str(tools.lcm_jar)]
            _run([*javac, "-d", class_dir, *java_files])
            _run(["jar", "--create", "--file", built_jar, "-C", class_dir, "."])
            jar_path.parent.mkdir(exist_ok=True)
            _write_atomically(jar_path, built_jar.read_bytes())
        stamp.update(java_key=key, jar=_sha256(jar_path.read_bytes()))
        _write_stamp(package_dir, stamp)
    if not quiet:
        print(f"lcmtypes: built {PACKAGE}/{JAR_RELATIVE_PATH} ({len(java_files)} classes)")
    return True


def check(package_dir: Path = PACKAGE_DIR, *, java: bool = False) -> list[str]:
    """Change nothing; name every installed binding that differs from what lcm-gen makes now."""
    tools = find_lcm_tools()
    sources = lcm_sources(package_dir)
    stale = stale_modules(installed_modules(package_dir), generate_python(sources, tools))
    jar_path = package_dir / JAR_RELATIVE_PATH
    if java and not _java_is_current(
        _read_stamp(package_dir), source_key(sources, tools.version), jar_path
    ):
        reason = "older than the .lcm sources" if jar_path.exists() else "missing"
        stale.append(f"{PACKAGE}/{JAR_RELATIVE_PATH} ({reason})")
    return stale


def jar_class_names(jar_path: Path) -> set[str]:
    """Return the fully qualified names of the classes in a jar, e.g. 'lcmtypes.heartbeat_t'."""
    with zipfile.ZipFile(jar_path) as jar:
        return {
            name.removesuffix(".class").replace("/", ".")
            for name in jar.namelist()
            if name.endswith(".class")
        }


def main(argv: Sequence[str] | None = None) -> int:
    """Command line: ``python -m lcmtypes.build [--quiet] [--check] [--java]``."""
    parser = argparse.ArgumentParser(prog="python -m lcmtypes.build", description=__doc__)
    parser.add_argument("--quiet", action="store_true", help="print errors only")
    parser.add_argument(
        "--check",
        action="store_true",
        help="change nothing; exit 1 naming the stale files if the installed bindings differ "
        "from what lcm-gen generates now",
    )
    parser.add_argument(
        "--java", action="store_true", help=f"also build {PACKAGE}/{JAR_RELATIVE_PATH} for lcm-spy"
    )
    args = parser.parse_args(argv)
    try:
        if args.check:
            stale = check(java=args.java)
            if stale:
                command = "python -m lcmtypes.build" + (" --java" if args.java else "")
                print(f"lcmtypes: stale bindings; run {command}:", file=sys.stderr)
                for entry in stale:
                    print(f"  {entry}", file=sys.stderr)
                return 1
            if not args.quiet:
                print("lcmtypes: bindings up to date")
            return 0
        build_python(quiet=args.quiet)
        if args.java:
            build_java(quiet=args.quiet)
    except BuildError as error:
        print(f"lcmtypes.build: {error}", file=sys.stderr)
        return 2
    return 0


def _java_is_current(stamp: dict[str, Any], key: str, jar_path: Path) -> bool:
    return (
        stamp.get("java_key") == key
        and jar_path.is_file()
        and stamp.get("jar") == _sha256(jar_path.read_bytes())
    )


def _run(command: Sequence[str | Path]) -> str:
    args = [str(part) for part in command]
    try:
        result = subprocess.run(args, capture_output=True, text=True, check=False)
    except FileNotFoundError as error:
        raise BuildError(f"cannot run {args[0]}: {error.strerror}") from error
    if result.returncode != 0:
        output = (result.stdout + result.stderr).strip()
        raise BuildError(f"{Path(args[0]).name} failed (exit {result.returncode}):\n{output}")
    return result.stdout


@contextmanager
def _locked(package_dir: Path) -> Iterator[None]:
    # Several processes may start at once and each run the build; a lock on the folder itself
    # serializes them without leaving a lock file behind.
    fd = os.open(package_dir, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)


def _read_stamp(package_dir: Path) -> dict[str, Any]:
    try:
        stamp = json.loads((package_dir / STAMP_NAME).read_text())
    except (OSError, ValueError):
        return {}
    return stamp if isinstance(stamp, dict) else {}


def _write_stamp(package_dir: Path, stamp: dict[str, Any]) -> None:
    text = json.dumps(stamp, indent=1, sort_keys=True) + "\n"
    _write_atomically(package_dir / STAMP_NAME, text.encode())


def _write_atomically(path: Path, data: bytes) -> None:
    # Processes importing lcmtypes meanwhile must see the old file or the new one, never half.
    with tempfile.NamedTemporaryFile(dir=path.parent, prefix=f".{path.name}.", delete=False) as tmp:
        tmp.write(data)
    os.chmod(tmp.name, 0o644)
    os.replace(tmp.name, path)


def _digests(files: dict[str, bytes]) -> dict[str, str]:
    return {name: _sha256(data) for name, data in files.items()}


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


if __name__ == "__main__":
    sys.exit(main())
