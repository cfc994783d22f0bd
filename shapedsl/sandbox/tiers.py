"""Execution tiers.  Functions inside the subset run as IR (interpreter or numba).  With
``allow_python=True``, functions that fail the subset (a helper class, try/except, a lambda)
are not lost: they run under RestrictedPython in the worker process (``shapedsl.sandbox``),
and so do the functions that call them.  Their subset errors become SD210 warnings."""
from __future__ import annotations

from typing import Optional

from shapedsl import ir
from shapedsl.diagnostics import Diagnostic, Severity, error

SUBSET, PYTHON = "subset", "python"


def top_level_defs(tree) -> dict[str, tuple[int, int]]:
    out = {}
    for st in tree.children:
        node = st
        if getattr(node, "data", None) == "decorated":
            node = node.children[-1]
        if getattr(node, "data", None) == "funcdef" and not node.meta.empty:
            out[str(node.children[0])] = (st.meta.line, st.meta.end_line)
    return out


def python_functions(diags: list[Diagnostic], defs: dict[str, tuple[int, int]],
                     module: Optional[ir.Module]) -> Optional[set[str]]:
    """The functions that must run in the RestrictedPython tier, or None if the whole file
    must (an error outside every function, e.g. a class or an import at module level)."""
    tier: set[str] = set()
    for d in diags:
        if not d.is_error:
            continue
        owner = next((n for n, (lo, hi) in defs.items() if lo <= d.span.line <= hi), None)
        if owner is None:
            return None
        tier.add(owner)
    if module is not None:          # callers of python-tier functions join them
        changed = True
        while changed:
            changed = False
            for name, fn in module.functions.items():
                if name in tier:
                    continue
                if any(isinstance(n, ir.Name) and n.id in tier for n in ir.walk(fn.body)):
                    tier.add(name)
                    changed = True
    return tier


def soften(diags: list[Diagnostic]) -> list[Diagnostic]:
    """Subset errors that the RestrictedPython tier absorbs, as warnings."""
    return [Diagnostic("SD210", Severity.WARNING, d.span, f"{d.message} (runs in the RestrictedPython tier)",
                       d.hint) if d.is_error else d for d in diags]


def restricted_errors(source: str, filename: str) -> list[Diagnostic]:
    """Compile (never run) with RestrictedPython; its refusals as SD211 errors."""
    from shapedsl.diagnostics import Span
    try:
        from shapedsl.sandbox.restricted import compile_source
    except ImportError as exc:
        return [error("SD211", Span(filename, 1, 1), f"the RestrictedPython tier needs RestrictedPython ({exc})",
                      "pip install 'shapedsl[python]'")]
    res = compile_source(source, filename)
    out = []
    for msg in res.errors:
        line = 1
        if msg.startswith("Line "):
            try:
                line = int(msg.split()[1].rstrip(":"))
            except ValueError:
                pass
        out.append(error("SD211", Span(filename, line, 1), f"RestrictedPython: {msg}"))
    return out
