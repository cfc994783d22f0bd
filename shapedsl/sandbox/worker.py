"""The worker process: newline-delimited JSON requests on stdin, one JSON answer per line on
stdout.  Started by :mod:`shapedsl.sandbox.client` with rlimits, a scrubbed environment and no
inherited descriptors; it only ever answers with plain data (numbers, strings), never pickles.
"""
from __future__ import annotations

import hashlib
import json
import sys
import traceback

from shapedsl.diagnostics import InvalidOutputError, ResourceLimitError, ShapeDSLError, UserCodeError
from shapedsl.library import compile_library
from shapedsl.limits import Limits
from shapedsl.runtime.boundary import parts_to_wire, validate_parts
from shapedsl.sandbox.restricted import compile_source, run_function
from shapedsl.values import FIELDS, CoordFrame, Part

MAX_ANSWER = 8 * 1024 * 1024


def _parts(result, function: str) -> list:
    """The RestrictedPython tier's result (CPython Part objects) as shapedsl Parts, checked and
    sent exactly as an in-process call's (shapedsl.runtime.boundary)."""
    if isinstance(result, list):
        result = [Part(*(getattr(p, k) for k in FIELDS), name=getattr(p, "name", None), origin=function)
                  if all(hasattr(p, k) for k in FIELDS) else p for p in result]
    return parts_to_wire(validate_parts(result, f"{function}()"))


def _line_of(exc: BaseException, filename: str):
    for frame in reversed(traceback.extract_tb(exc.__traceback__)):
        if frame.filename == filename:
            return frame.lineno
    return None


_CODE: dict = {}


def handle(req: dict) -> dict:
    mode, source, filename = req["mode"], req["source"], req.get("filename", "<library>")
    args, kwargs, seed = req.get("args", []), req.get("kwargs", {}), req.get("seed", 0)
    key = hashlib.sha256((mode + "\0" + filename + "\0" + source).encode()).hexdigest()
    try:
        if mode == "python":
            code = _CODE.get(key)
            if code is None:
                res = compile_source(source, filename)
                if res.errors or res.code is None:
                    return {"ok": False, "kind": "compile", "message": "; ".join(res.errors)[:2000]}
                code = _CODE[key] = res.code
            return {"ok": True, "parts": _parts(run_function(code, req["function"], args, kwargs, seed), req["function"])}
        lib = _CODE.get(key)
        if lib is None:
            lib = _CODE[key] = compile_library(source, filename, search_dirs=tuple(req.get("search_dirs", ())))
        frame_args = [CoordFrame(*a["frame"]) if isinstance(a, dict) and set(a) == {"frame"} else a for a in args]
        limits = Limits(**{k: v for k, v in req.get("limits", {}).items() if k != "isolate"})
        parts = lib.call(req["function"], *frame_args, seed=seed, limits=limits, **kwargs)
        return {"ok": True, "parts": parts_to_wire(parts)}
    except MemoryError:
        return {"ok": False, "kind": "limit", "resource": "memory_mb", "message": "out of memory"}
    except RecursionError:
        return {"ok": False, "kind": "limit", "resource": "call_depth", "message": "recursion too deep"}
    except Exception as exc:  # noqa: BLE001 - user code raised; report it as data
        if isinstance(exc, InvalidOutputError):
            return {"ok": False, "kind": "invalid", "message": str(exc)[:2000]}
        if isinstance(exc, UserCodeError):
            return {"ok": False, "kind": "user", "error_type": exc.error_type, "message": exc.user_message,
                    "line": exc.line}
        if isinstance(exc, ResourceLimitError):
            return {"ok": False, "kind": "limit", "resource": exc.resource, "message": str(exc)}
        if isinstance(exc, ShapeDSLError):
            return {"ok": False, "kind": "invalid" if isinstance(exc, InvalidOutputError) or "part" in str(exc)
                    else "error", "message": str(exc)[:2000]}
        return {"ok": False, "kind": "user", "error_type": type(exc).__name__, "message": str(exc)[:2000],
                "line": _line_of(exc, filename)}


def main() -> None:
    out = sys.stdout
    sys.stdout = sys.stderr = open("/dev/null", "w")   # user code cannot write to the channel
    # start-up before "ready" (a call's deadline excludes it): imports, the parser's tables and
    # the prelude are built once here, not inside the first call
    compile_library("X = 1\n", "<warm-up>")
    out.write("ready\n")
    out.flush()
    for line in sys.stdin:
        try:
            answer = handle(json.loads(line))
        except Exception as exc:  # noqa: BLE001 - a malformed request
            answer = {"ok": False, "kind": "error", "message": f"bad request: {exc}"}
        text = json.dumps(answer)
        if len(text) > MAX_ANSWER:
            text = json.dumps({"ok": False, "kind": "limit", "resource": "parts", "message": "answer too large"})
        out.write(text + "\n")
        out.flush()


if __name__ == "__main__":
    main()
