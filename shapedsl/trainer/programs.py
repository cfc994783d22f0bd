"""Calls as programs: executing decoded calls with shapedsl, and writing them as program files."""
from __future__ import annotations

from typing import Optional, Sequence

from shapedsl.diagnostics import ShapeDSLError
from shapedsl.library import Library
from shapedsl.sampling import Call
from shapedsl.values import CoordFrame, Part

from shapedsl.trainer.tokenizer import MAKE_PART


def call_key(call: Call) -> tuple:
    """A hashable key of a call (function, frame, parameter values)."""
    return (call.function, call.frame.as_tuple(), tuple(call.params.items()))


class Executor:
    """Runs calls through the library (the reference interpreter), memoised per call, since
    sampled programs repeat the same calls often."""

    def __init__(self, lib: Library, cache_size: int = 50_000):
        self.lib = lib
        self.cache: dict = {}
        self.cache_size = cache_size

    def run(self, call: Call) -> Optional[tuple]:
        """The parts of one call (origin = its function), or None when it raises."""
        if call.function == MAKE_PART:
            f = call.frame
            return (Part(*f.as_tuple(), name=call.params.get("label"), origin=MAKE_PART),)
        key = call_key(call)
        if key in self.cache:
            return self.cache[key]
        try:
            parts = tuple(self.lib.call(call.function, call.frame, **call.params))
        except ShapeDSLError:
            parts = None
        if len(self.cache) >= self.cache_size:
            self.cache.clear()
        self.cache[key] = parts
        return parts

    def run_all(self, calls: Sequence[Call]) -> Optional[list[Call]]:
        """The calls with their parts filled in, or None when any call fails or makes no part."""
        out = []
        for c in calls:
            parts = self.run(c)
            if not parts:
                return None
            out.append(Call(c.function, c.frame, dict(c.params), parts))
        return out


def _num(v: float) -> str:
    r = repr(round(float(v), 6))
    return "0.0" if r == "-0.0" else r


def _value(v) -> str:
    if isinstance(v, bool) or isinstance(v, int):
        return repr(v)
    if isinstance(v, float):
        return _num(v)
    return repr(v)


def frame_text(f: CoordFrame) -> str:
    return "CoordFrame(" + ", ".join(_num(v) for v in f.as_tuple()) + ")"


def call_text(c: Call) -> str:
    if c.function == MAKE_PART:
        return f"make_part({c.params.get('label') or 'part'!r}, " + ", ".join(_num(v) for v in c.frame.as_tuple()) + ")"
    args = [frame_text(c.frame)] + [f"{k}={_value(v)}" for k, v in c.params.items()]
    return f"{c.function}(" + ", ".join(args) + ")"


def program_source(calls: Sequence[Call], header: str = "", library_module: str = "library") -> str:
    """A shape program (``program() -> List[Part]``) making these calls, in this order."""
    lines = []
    if header:
        lines.append('"""' + header.replace('"""', "'''") + '"""')
    lines += [f"from {library_module} import *", "", "", "def program() -> List[Part]:", "    parts = []"]
    for c in calls:
        if c.function == MAKE_PART:
            lines.append(f"    parts.append({call_text(c)})")
        else:
            lines.append(f"    parts += {call_text(c)}")
    lines.append("    return parts")
    return "\n".join(lines) + "\n"


def traced_program(lib: Library, path, args: tuple = (), source: Optional[str] = None
                   ) -> tuple[list[Part], list[Call]]:
    """Run a program file (``program(*args)`` over ``lib``; ``source`` replaces the file's text)
    and return its parts and its calls: the library calls it made, then its top-level
    ``make_part`` leftovers (parts no library function made), as
    :func:`~shapedsl.trainer.tokenizer.make_part_call` calls."""
    from pathlib import Path

    from shapedsl.library import compile_library, copy_out, read_file, search_dirs_for, validate_parts
    from shapedsl.sampling import calls_from_trace
    from shapedsl.trainer.tokenizer import make_part_call
    p = Path(path)
    prog = compile_library(read_file(p) if source is None else source, str(p), search_dirs=search_dirs_for(p))
    trace: list = []
    # the program's own library object does not carry the imported library's signatures, so
    # the trace is read against ``lib`` (the same functions)
    result = copy_out(prog._run("program", list(args), {}, 0, prog.limits, trace), "program()")
    parts = validate_parts(result, "program()")
    calls = calls_from_trace(lib, [(n, copy_out(b, f"{n}()"), copy_out(r, f"{n}()")) for n, b, r in trace])
    return parts, list(calls) + [make_part_call(p) for p in parts if p.origin is None]
