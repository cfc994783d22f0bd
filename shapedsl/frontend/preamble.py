"""Is a copied default-ops preamble exactly the documented one?

A library may re-declare ``class Part``, ``class CoordFrame``, ``make_part`` and
``group_parts`` (LLMs copy them from the prompt).  shapedsl skips such a copy and uses its
built-in definitions, which is only right when the copy means the same: the same code as the
documented text (``stdlib/preamble.py`` for the classes, ``stdlib/prelude.py`` for the two
functions) up to whitespace, comments, doc-strings and annotations (none of which CPython
runs).  :func:`difference` says where a copy differs.
"""
from __future__ import annotations

import ast
import functools
from typing import Optional

from shapedsl.stdlib import prelude_source, preamble_source


def _normalise_tree(tree: ast.AST) -> str:
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.ClassDef, ast.Module)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
                    and isinstance(body[0].value.value, str):
                node.body = body[1:] or [ast.Pass()]
        if isinstance(node, ast.FunctionDef):
            node.returns = None
        if isinstance(node, ast.arg):
            node.annotation = None
    return ast.unparse(tree)


@functools.lru_cache(maxsize=None)
def documented() -> dict[str, str]:
    """The normalised text of each documented preamble definition, by name."""
    out = {}
    for source in (preamble_source(), prelude_source()):
        for node in ast.parse(source).body:
            if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
                out[node.name] = _normalise_tree(ast.Module([node], []))
    return out


def normalise(source: str) -> Optional[str]:
    """The normalised text of one top-level definition's source, or None if CPython cannot parse it."""
    try:
        return _normalise_tree(ast.parse(source))
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return None


def difference(name: str, source: str) -> Optional[tuple[str, str]]:
    """None if ``source`` (the copied definition of ``name``) is the documented one; else the
    first differing line of the copy and of the documented text (either may be "")."""
    want = documented()[name]
    got = normalise(source)
    if got == want:
        return None
    if got is None:
        return ("(not parsed)", want.splitlines()[0])
    g, w = got.splitlines(), want.splitlines()
    for i in range(max(len(g), len(w))):
        a = g[i] if i < len(g) else ""
        b = w[i] if i < len(w) else ""
        if a != b:
            return a.strip(), b.strip()
    return got.splitlines()[0], want.splitlines()[0]
