"""Print the cache key (or the requirement lines) of the dependency spec in setup.cfg."""

from __future__ import annotations

import configparser
import hashlib
import sys


def requirements(setup_cfg: str) -> list[str]:
    """Return install_requires plus every extra, one requirement per entry."""
    parser = configparser.ConfigParser()
    parser.read(setup_cfg)
    lines = parser["options"]["install_requires"].split("\n")
    for extra in parser["options.extras_require"].values():
        lines += extra.split("\n")
    return [line.strip() for line in lines if line.strip()]


def main() -> None:
    args = sys.argv[1:]
    if args[0] == "--requirements":
        print("\n".join(requirements(args[1])))
        return
    spec = "\n".join([sys.version.split()[0], *requirements(args[0])])
    print(hashlib.sha256(spec.encode()).hexdigest()[:16])


if __name__ == "__main__":
    main()
