"""The worker process: newline-delimited JSON requests on stdin, one JSON answer per line on
stdout.  Started by :mod:`shapedsl.sandbox.client` with rlimits, a scrubbed environment and no
inherited descriptors; it only ever answers with plain data (numbers, strings), never pickles.
"""
from __future__ import annotations

import hashlib
import json
import math
import sys
import traceback

MAX_ANSWER = 8 * 1024 * 1024


def _parts(result) -> list:
    if not isinstance(result, list):
        raise _Invalid(f"returned {type(result).__name__}, not a list of parts")
    out = []
    for i, p in enumerate(result):
        vals = []
        for k in ("width", "height", "depth", "x_pos", "y_pos", "z_pos"):
            v = getattr(p, k, None)
            if type(v) not in (int, float) or not math.isfinite(v):
                raise _Invalid(f"part {i} has {k} = {v!r}")
            vals.append(float(v))
        name = getattr(p, "name", None)
        if name is not None and not isinstance(name, str):
            raise _Invalid(f"part {i} has a name of type {type(name).__name__}")
        out.append(vals + [name])
    return out


class _Invalid(Exception):
    pass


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
            from shapedsl.sandbox.restricted import compile_source, run_function
            code = _CODE.get(key)
            if code is None:
                res = compile_source(source, filename)
                if res.errors or res.code is None:
                    return {"ok": False, "kind": "compile", "message": "; ".join(res.errors)[:2000]}
                code = _CODE[key] = res.code
            return {"ok": True, "parts": _parts(run_function(code, req["function"], args, kwargs, seed))}
        import shapedsl
        from shapedsl.limits import Limits
        lib = _CODE.get(key)
        if lib is None:
            lib = _CODE[key] = shapedsl.compile_library(source, filename, search_dirs=tuple(req.get("search_dirs", ())))
        frame_args = [shapedsl.CoordFrame(*a["frame"]) if isinstance(a, dict) and set(a) == {"frame"} else a for a in args]
        limits = Limits(**{k: v for k, v in req.get("limits", {}).items() if k != "isolate"})
        parts = lib.call(req["function"], *frame_args, seed=seed, limits=limits, **kwargs)
        return {"ok": True, "parts": [list(map(float, p.as_tuple())) + [p.name] for p in parts]}
    except _Invalid as exc:
        return {"ok": False, "kind": "invalid", "message": str(exc)}
    except MemoryError:
        return {"ok": False, "kind": "limit", "resource": "memory_mb", "message": "out of memory"}
    except RecursionError:
        return {"ok": False, "kind": "limit", "resource": "call_depth", "message": "recursion too deep"}
    except Exception as exc:  # noqa: BLE001 - user code raised; report it as data
        from shapedsl.diagnostics import InvalidOutputError, ResourceLimitError, ShapeDSLError, UserCodeError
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
    import shapedsl
    import shapedsl.sandbox.restricted  # noqa: F401
    shapedsl.compile_library("X = 1\n", "<warm-up>")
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
