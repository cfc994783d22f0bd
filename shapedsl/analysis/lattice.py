"""The type lattice of :mod:`shapedsl.analysis.typeinfer` and what built-ins, ``math`` and ``random`` return.

``Type(kind, args)``: kinds ``int float bool str None Part CoordFrame function module range``,
``list`` (args: element), ``tuple`` (the items), ``dict`` (key, value), ``iter`` (element),
``union`` (members, none a union), ``unknown`` (top) and ``never`` (bottom, the element of
``[]``).  :func:`join` is the least upper bound (unions wider than ``MAX_UNION`` members are
``unknown``).
"""
from __future__ import annotations

from dataclasses import dataclass

from shapedsl.ir import T

MAX_UNION = 6


@dataclass(frozen=True)
class Type:
    kind: str
    args: tuple = ()

    def __str__(self) -> str:
        if self.kind == "union":
            return " | ".join(str(a) for a in self.args)
        if self.kind in ("list", "iter") and self.args:
            return f"{self.kind}[{self.args[0]}]"
        if self.kind in ("tuple", "dict"):
            return f"{self.kind}[{', '.join(str(a) for a in self.args)}]"
        if self.kind == "function" and self.args:
            return f"function {self.args[0]}"
        return self.kind

    @property
    def members(self) -> tuple["Type", ...]:
        return self.args if self.kind == "union" else (self,)


INT, FLOAT, BOOL, STR, NONE = Type("int"), Type("float"), Type("bool"), Type("str"), Type("None")
PART, FRAME, RANGE, UNKNOWN, NEVER = Type("Part"), Type("CoordFrame"), Type("range"), Type("unknown"), Type("never")
NUMBER = Type("union", (FLOAT, INT))
# a frame whose fields are floats (what a grid of frames from a float array gives); a backend
# that compiles for such frames seeds its parameter with it (``CoordFrame`` fields are int or float)
FLOAT_FRAME = Type("CoordFrame", (FLOAT,))
MODULE, FUNCTION = Type("module"), Type("function")

# The one vocabulary of type names that every stage reads: the kinds that are run-time values
# (the interface contract's), the kinds that are callables, and the scalar types with the
# Python type of their values and the one-letter code the backends use for them (the compiled
# path's kinds, the numba generator's representations ``i f b s``; numba adds representations
# of its own for what it stores differently: see shapedsl.backends.numba.types).
VALUE_KINDS = frozenset({"int", "float", "bool", "str", "None", "Part", "CoordFrame", "list", "tuple", "dict",
                         "range", "iter"})
CALLABLE_KINDS = frozenset({"function", "module", "method"})
SCALARS = {INT: (int, "i"), FLOAT: (float, "f"), BOOL: (bool, "b"), STR: (str, "s")}
PYTHON_TYPES = {t: py for t, (py, _) in SCALARS.items()}
CODES = {t: code for t, (_, code) in SCALARS.items()}
CODE_OF_PYTHON_TYPE = {py: code for py, code in SCALARS.values()}


def list_of(t: Type) -> Type:
    return Type("list", (t,))


def iter_of(t: Type) -> Type:
    return Type("iter", (t,))


_FROM_ANNOTATION = {T.INT: INT, T.FLOAT: FLOAT, T.BOOL: BOOL, T.STR: STR, T.FRAME: FRAME, T.PART: PART,
                    T.NONE: NONE}


def from_annotation(t: T) -> Type:
    return _FROM_ANNOTATION.get(t, UNKNOWN)


def join(a: Type, b: Type) -> Type:
    """The least upper bound of two types."""
    if a == NEVER or a == b:
        return b
    if b == NEVER:
        return a
    if a == UNKNOWN or b == UNKNOWN:
        return UNKNOWN
    if a.kind == b.kind and a.kind in ("list", "iter"):
        return Type(a.kind, (join(a.args[0], b.args[0]),))
    if a.kind == b.kind == "dict":
        return Type("dict", (join(a.args[0], b.args[0]), join(a.args[1], b.args[1])))
    if a.kind == b.kind == "tuple" and len(a.args) == len(b.args):
        return Type("tuple", tuple(join(x, y) for x, y in zip(a.args, b.args)))
    if a.kind == b.kind == "CoordFrame":      # a float frame is a frame
        return FRAME
    members: list[Type] = list(a.members)
    for m in b.members:
        for i, have in enumerate(members):
            if have.kind == m.kind and (m.kind in ("list", "iter", "dict") or have == m):
                members[i] = join(have, m)
                break
        else:
            members.append(m)
    if any(m == UNKNOWN for m in members) or len(members) > MAX_UNION:
        return UNKNOWN
    if len(members) == 1:
        return members[0]
    return Type("union", tuple(sorted(members, key=str)))


def field_type(t: Type):
    """The type of a field (``.width`` ...) of a Part or CoordFrame value of type t, or None."""
    if not all(m.kind in ("Part", "CoordFrame") for m in t.members):
        return None
    return join_all(m.args[0] if m.args else NUMBER for m in t.members)


def join_all(types) -> Type:
    out = NEVER
    for t in types:
        out = join(out, t)
    return out


def is_numeric(t: Type) -> bool:
    return all(m.kind in ("int", "float", "bool") for m in t.members) and t != NEVER


def element(t: Type) -> Type:
    """The type of what iterating over a value of type t gives."""
    if t == NEVER:
        return NEVER
    out = NEVER
    for m in t.members:
        if m.kind in ("list", "iter"):
            out = join(out, m.args[0])
        elif m.kind == "tuple":
            out = join(out, join_all(m.args))
        elif m.kind == "dict":
            out = join(out, m.args[0])
        elif m == RANGE:
            out = join(out, INT)
        elif m == STR:
            out = join(out, STR)
        else:
            return UNKNOWN
    return UNKNOWN if out == NEVER and t.kind != "list" else out


# ------------------------------------------------------------------ call result tables
BUILTIN_RESULTS = {"len": INT, "int": INT, "float": FLOAT, "bool": BOOL, "str": STR, "isinstance": BOOL,
                    "any": BOOL, "all": BOOL, "range": RANGE, "Part": PART, "CoordFrame": FRAME,
                    "print": NONE}
MATH_RESULTS = {"floor": INT, "ceil": INT, "trunc": INT, "isclose": BOOL, "isfinite": BOOL, "isinf": BOOL,
                 "isnan": BOOL, "pi": FLOAT, "e": FLOAT, "tau": FLOAT, "inf": FLOAT, "nan": FLOAT}
RANDOM_RESULTS = {"randint": INT, "randrange": INT, "shuffle": NONE}
PRELUDE_RESULTS = {"make_part": PART, "group_parts": FRAME}
STR_METHODS = {"split": list_of(STR), "startswith": BOOL, "endswith": BOOL, "index": INT, "count": INT,
                "find": INT, "isdigit": BOOL, "isalpha": BOOL}


def facade_attr(module: str, attr: str) -> Type:
    if module == "math":
        return MATH_RESULTS.get(attr, FLOAT) if attr in ("pi", "e", "tau", "inf", "nan") else \
            Type("function", (f"math.{attr}",))
    return Type("function", (f"random.{attr}",))


def facade_call(name: str, args: list[Type]) -> Type:
    module, _, attr = name.partition(".")
    if module == "math":
        return MATH_RESULTS.get(attr, FLOAT)
    if attr in ("choice",):
        return element(args[0]) if args else UNKNOWN
    if attr in ("choices", "sample"):
        return list_of(element(args[0])) if args else UNKNOWN
    return RANDOM_RESULTS.get(attr, FLOAT)
