"""Children that cannot outlive the process that started them (Linux ``PR_SET_PDEATHSIG``)."""

from __future__ import annotations

import ctypes
import signal

PR_SET_PDEATHSIG = 1
# looked up here, in the parent: between fork and exec the child only calls it
_PRCTL = ctypes.CDLL(None, use_errno=True).prctl


def die_with_parent() -> None:
    """``preexec_fn`` for ``subprocess.Popen``: the child gets SIGTERM when its parent dies.

    A supervisor that is itself killed with SIGKILL gets no chance to stop its children; the
    kernel does it instead.
    """
    _PRCTL(PR_SET_PDEATHSIG, signal.SIGTERM, 0, 0, 0)
