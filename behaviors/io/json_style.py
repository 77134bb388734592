"""The JSON text style of behavior files: two-space indent, ``"key" : value``, inline arrays."""

from __future__ import annotations

import json
from typing import Any

INDENT = "  "


def dumps(value: Any) -> str:
    """Behavior-file text of a JSON value, ending with a newline.

    Objects put one entry per line; arrays stay on their opening line (``[ {`` ... ``}, {`` ...
    ``} ]``) and do not deepen the indent, so nested children read like a file browser. Empty
    arrays are ``[ ]`` and empty objects ``{ }``.
    """
    return _dumps(value, 0) + "\n"


def _dumps(value: Any, depth: int) -> str:
    if isinstance(value, dict):
        if not value:
            return "{ }"
        inner = INDENT * (depth + 1)
        entries = ",\n".join(
            f"{inner}{json.dumps(key)} : {_dumps(item, depth + 1)}" for key, item in value.items()
        )
        return "{\n" + entries + "\n" + INDENT * depth + "}"
    if isinstance(value, (list, tuple)):
        if not value:
            return "[ ]"
        return "[ " + ", ".join(_dumps(item, depth) for item in value) + " ]"
    if isinstance(value, float):
        return repr(value)
    return json.dumps(value, ensure_ascii=False)
