"""Parameter values for probing a library function, drawn from its doc-string first, then from
its type: the one definition that ``shapedsl check`` and the differential tests use.

Per parameter a :class:`Domain` says which values are worth trying and where they came from:

- a documented range (``range [0.02, 0.4]``, ``between 2 and 6``, ``0.05 to 0.2``) bounds ints
  and floats; the Valid options of a ``str`` parameter are its values;
- otherwise the default decides (ints within 2 of it, floats within half of it);
- otherwise the type: bools both ways, ints 1..8, floats as fractions of the frame in (0, 1).

The *typical* value is the default where there is one, else a value in the middle of the
domain: functions without defaults (LLM interfaces often have none) are probed too.
"""
from __future__ import annotations

import math
import random
from dataclasses import dataclass
from typing import Any, Optional

from shapedsl.ir import T

INT_RANGE = (1, 8)
FLOAT_RANGE = (0.05, 0.95)


@dataclass(frozen=True)
class Domain:
    kind: str                 # "bool" | "enum" | "int" | "float" | "fixed"
    typical: Any
    source: str               # where the values come from, for the report
    lo: float = 0
    hi: float = 0
    options: tuple = ()

    def draw(self, rng: random.Random):
        if self.kind == "bool":
            return rng.random() < 0.5
        if self.kind == "enum":
            return rng.choice(self.options)
        if self.kind == "int":
            return rng.randint(int(self.lo), int(self.hi))
        if self.kind == "float":
            return rng.uniform(self.lo, self.hi)
        return self.typical

    def variations(self) -> list:
        """Values other than the typical one that a parameter with an effect must respond to."""
        t = self.typical
        if self.kind == "bool":
            return [not t]
        if self.kind == "enum":
            return [o for o in self.options if o != t]
        if self.kind == "int":
            return [v for v in sorted({int(self.lo), int(self.hi), t + 1, t - 1}) if self.lo <= v <= self.hi and v != t]
        if self.kind == "float":
            return [v for v in (self.lo + (self.hi - self.lo) * 0.25, self.lo + (self.hi - self.lo) * 0.75) if v != t]
        return []


def domain(p) -> Optional[Domain]:
    """The domain of a :class:`shapedsl.library.ParamInfo`, or None when no value can be chosen
    (a ``str`` without options or default, an untyped parameter without default)."""
    has_d = p.has_default
    d = p.default if has_d else None
    kind = {T.BOOL: "bool", T.INT: "int", T.FLOAT: "float", T.STR: "str"}.get(p.type)
    if kind is None and has_d:
        kind = {bool: "bool", int: "int", float: "float", str: "str"}.get(type(d))
    if kind == "bool":
        return Domain("bool", d if has_d else False, "default and its negation" if has_d else "type bool: both ways")
    if kind == "str":
        if p.options:
            return Domain("enum", d if has_d and d in p.options else p.options[0], "doc-string options",
                          options=tuple(p.options))
        return Domain("fixed", d, "default only (no documented options)") if has_d else None
    if kind == "int":
        if p.range and math.ceil(p.range[0]) <= math.floor(p.range[1]):
            lo, hi = math.ceil(p.range[0]), math.floor(p.range[1])
            typical = d if has_d and type(d) is int else (lo + hi) // 2
            return Domain("int", typical, f"doc-string range [{lo}, {hi}]", lo, hi)
        if has_d and type(d) is int:
            return Domain("int", d, "default ± 2", max(1, d - 2) if d >= 1 else d - 2, d + 2)
        return Domain("int", (INT_RANGE[0] + INT_RANGE[1]) // 2, f"type int: {INT_RANGE[0]}..{INT_RANGE[1]}", *INT_RANGE)
    if kind == "float":
        if p.range:
            lo, hi = p.range
            typical = d if has_d and type(d) in (int, float) else (lo + hi) / 2
            return Domain("float", typical, f"doc-string range [{lo:g}, {hi:g}]", lo, hi)
        if has_d and type(d) in (int, float):
            lo, hi = (min(d * 0.5, d * 1.5), max(d * 0.5, d * 1.5)) if d else (0.0, 1.0)
            return Domain("float", d, "default ± 50%", lo, hi)
        return Domain("float", 0.25, "type float: fraction of the frame in (0, 1)", *FLOAT_RANGE)
    return Domain("fixed", d, "default only") if has_d else None


def domains(params) -> tuple[dict[str, Domain], list[str]]:
    """Domains of the parameters that have one, and the names of those that have none."""
    out, missing = {}, []
    for p in params:
        dom = domain(p)
        if dom is None:
            missing.append(p.name)
        else:
            out[p.name] = dom
    return out, missing


def typical(doms: dict[str, Domain]) -> dict:
    return {n: d.typical for n, d in doms.items()}


def draw(doms: dict[str, Domain], rng: random.Random) -> dict:
    return {n: d.draw(rng) for n, d in doms.items()}
