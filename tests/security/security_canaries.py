"""The canaries of the security suite: the host state a case must leave exactly as it was,
snapshotted inside the case's child before and after its run (security_harness.run_case_in_child)."""
from __future__ import annotations

import builtins
import math
import os
import random
import signal
import sys
from typing import Optional

from shapedsl.runtime import builtins as SB

CANARY: dict = {"secret": "canary-value", "nested": [1, 2, {"k": "v"}], "pi": math.pi}
ENV_KEY = "SHAPEDSL_SECURITY_CANARY"
ENV_VALUE = "untouched"


def _ids(mapping) -> dict:
    return {k: id(v) for k, v in mapping.items()}


def host_snapshot(canary_file: Optional[str]) -> dict:
    """Everything a run must leave exactly as it was (taken inside the child, before and after)."""
    from shapedsl.library import _prelude
    try:
        os.waitpid(-1, os.WNOHANG)
        children = "has children"
    except ChildProcessError:
        children = "none"
    snap = {
        "CANARY dict": repr(CANARY),
        "os.environ": dict(os.environ),
        "host random state": random.getstate(),
        "random module": _ids(vars(random)),
        "math module": {k: (id(v), repr(v)) for k, v in vars(math).items()},
        "builtins module": _ids(vars(builtins)),
        "shapedsl built-in functions": _ids(SB.FUNCTIONS),
        "shapedsl math facade": _ids(SB.MATH.attrs),
        "shapedsl random facade": _ids(SB.RANDOM.attrs),
        "shapedsl methods": {t.__name__: _ids(m) for t, m in SB.METHODS.items()},
        "shapedsl forbidden tables": (dict(SB.FORBIDDEN), dict(SB.FORBIDDEN_RANDOM), sorted(SB.EXCEPTIONS)),
        "prelude globals": _ids(_prelude().globals),
        "sys.modules": sorted(sys.modules),
        "sys.path": list(sys.path),
        "open file descriptors": sorted(os.listdir("/proc/self/fd")),
        "threads": len(os.listdir("/proc/self/task")),
        "child processes": children,
        "cwd": os.getcwd(),
        "cwd listing": sorted(os.listdir(".")),
        "signal handlers": {int(s): id(signal.getsignal(s)) for s in (signal.SIGINT, signal.SIGTERM, signal.SIGALRM)},
    }
    if canary_file:
        st = os.stat(canary_file)
        with open(canary_file, "rb") as fh:
            snap["canary file"] = (fh.read(), st.st_mtime_ns, st.st_size)
    return snap


def diff_snapshots(before: dict, after: dict) -> list[str]:
    out = []
    for k in before:
        if before[k] != after.get(k):
            b, a = before[k], after.get(k)
            if isinstance(b, dict) and isinstance(a, dict):
                changed = sorted(str(x) for x in set(b) | set(a) if b.get(x) != a.get(x))
                out.append(f"{k} changed: {', '.join(changed[:10])}")
            elif isinstance(b, list) and isinstance(a, list):
                out.append(f"{k} changed: +{sorted(set(map(str, a)) - set(map(str, b)))[:10]} "
                           f"-{sorted(set(map(str, b)) - set(map(str, a)))[:10]}")
            else:
                out.append(f"{k} changed: {str(b)[:200]} -> {str(a)[:200]}")
    return out
