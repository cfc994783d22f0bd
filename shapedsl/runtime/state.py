"""Module state that a call can change, and how every call starts from the module as loaded.

A module's globals and its functions' default values are a value graph: a list inside a tuple
inside a default is as changeable as a list at the top.  :func:`is_frozen` says whether a value
holds no list, dict or set anywhere (then it is shared freely: the compiled path bakes it in as
a constant); :class:`ModuleSnapshot` records the rest once, at load, and puts a fresh copy back
after each call.  One copy serves a whole restore, so values that share a list at load share
it again afterwards, as in CPython.
"""
from __future__ import annotations

from shapedsl.diagnostics import ResourceLimitError

_MUTABLE = (list, dict, set)


def is_frozen(value) -> bool:
    """No list, dict or set is reachable from ``value`` through tuples (each tuple walked once,
    so an aliased tuple doubled 60 times costs 60 steps)."""
    t = type(value)
    if t in _MUTABLE:
        return False
    if t is not tuple:
        return True
    seen: set[int] = set()
    stack = [value]
    while stack:
        v = stack.pop()
        for item in v:
            ti = type(item)
            if ti in _MUTABLE:
                return False
            if ti is tuple and id(item) not in seen:
                seen.add(id(item))
                stack.append(item)
    return True


def thaw_copy(value, memo: dict, max_depth: int, depth: int = 0):
    """A copy of ``value`` in which every list, dict and set (and every tuple that holds one)
    is new; frozen parts are shared; ``memo`` (id -> copy) keeps aliasing and cycles."""
    t = type(value)
    if t not in _MUTABLE and t is not tuple:
        return value
    done = memo.get(id(value))
    if done is not None:
        return done[1]
    if depth > max_depth:
        raise ResourceLimitError("value_depth", f"module state nested more than {max_depth} deep")
    d = depth + 1
    if t is list:
        out: object = []
        memo[id(value)] = (value, out)          # the original is kept alive with its copy
        out.extend(thaw_copy(v, memo, max_depth, d) for v in value)
    elif t is dict:
        out = {}
        memo[id(value)] = (value, out)
        for k, v in value.items():
            out[k] = thaw_copy(v, memo, max_depth, d)      # keys are hashable: frozen
    elif t is set:
        out = set(value)                                    # items are hashable: frozen
        memo[id(value)] = (value, out)
    else:
        if is_frozen(value):
            memo[id(value)] = (value, value)
            return value
        out = tuple(thaw_copy(v, memo, max_depth, d) for v in value)
        memo[id(value)] = (value, out)
    return out


class ModuleSnapshot:
    """The changeable part of some modules' globals and of some functions' defaults, as loaded."""

    def __init__(self, namespaces: list[dict], functions: list, max_depth: int):
        self.max_depth = max_depth
        memo: dict = {}
        self.globals = [(g, {k: thaw_copy(v, memo, max_depth) for k, v in g.items() if not is_frozen(v)})
                        for g in namespaces]
        self.globals = [(g, saved) for g, saved in self.globals if saved]
        self.defaults = [(f, thaw_copy(f.defaults, memo, max_depth)) for f in functions
                         if not is_frozen(f.defaults)]
        self.empty = not self.globals and not self.defaults

    def restore(self) -> None:
        """Put the loaded values back (new copies, so the snapshot itself is never handed out)."""
        if self.empty:
            return
        memo: dict = {}
        for g, saved in self.globals:
            for k, v in saved.items():
                g[k] = thaw_copy(v, memo, self.max_depth)
        for f, d in self.defaults:
            f.defaults = thaw_copy(d, memo, self.max_depth)
