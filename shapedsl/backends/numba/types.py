"""The representations of the numba code generator: int ``i``, float ``f``, number ``n``
(int-or-float whose Python type depends on the data), bool ``b``, string constant ``S``, enum
index ``E``, opaque string ``FS``, part ``P``, part list ``L``, frame ``F`` (float fields) or
``Fn``, tuples ``("T", items)`` and lists ``("A", item)``; how shapedsl.analysis.typeinfer's types map onto
them (``from_infer``), how a value converts to a declared one and how they map to numba types."""
from __future__ import annotations

from dataclasses import dataclass, field

from shapedsl.analysis.lattice import CODE_OF_PYTHON_TYPE

# the representations of bool, int and float are the lattice's codes (strings have their own)
_NUMBER_CODES = {py: CODE_OF_PYTHON_TYPE[py] for py in (bool, int, float)}

NUM = ("i", "f", "n", "b")


class Unsupported(Exception):
    def __init__(self, what: str, span=None):
        super().__init__(what + (f" (line {span.line})" if span is not None else ""))
        self.what, self.span = what, span


EMPTY = ("A", None)          # `[]` before anything is appended: joins with any list type


def _num_join(types: set) -> str:
    """The codegen type of a value that is any of the number types ``types`` (a literal
    table's values): one type as itself, bools and ints an int, else int-or-float."""
    if len(types) == 1:
        return next(iter(types))
    return "i" if types <= {"i", "b"} else "n"


def conv(code: str, src, dst) -> str:
    if src == dst or src == EMPTY:
        return code
    if dst == "n" and src == "i":
        return f"nx(float({code}), st)"          # an int past 2**53 is not exact as a float
    if dst == "n" or dst == "f":
        return f"float({code})"
    if dst == "i" and src == "b":
        return f"np.int64({code})"
    raise Unsupported(f"cannot convert {src} to {dst}")


def nbtype(t) -> str:
    """The numba type of a value of codegen type t (for empty typed lists)."""
    if t == "P":
        return "PART_T"
    if t in ("i", "S", "E", "FS"):
        return "types.int64"
    if t == "b":
        return "types.boolean"
    if t in ("f", "n"):
        return "types.float64"
    if t == "L":
        return "types.ListType(PART_T)"
    if isinstance(t, tuple) and t[0] == "T":
        return "types.Tuple((" + "".join(nbtype(x) + ", " for x in t[1]) + "))"
    if isinstance(t, tuple) and t[0] == "A" and t[1] is not None:
        return f"types.ListType({nbtype(t[1])})"
    raise Unsupported(f"no numba type for {t}")


def elem_of(t):
    """Item type of an iterable codegen type, or None."""
    if t == "L":
        return "P"
    if isinstance(t, tuple) and t[0] == "A":
        return t[1]
    if isinstance(t, tuple) and t[0] == "T" and t[1] and all(x == t[1][0] for x in t[1]):
        return t[1][0]
    return None


def _lit(v) -> str:
    if type(v) is bool:
        return repr(v)
    if type(v) is int:
        return repr(v)
    if type(v) is float:
        return repr(v) if v == v and v not in (float("inf"), float("-inf")) else (
            "math.nan" if v != v else ("math.inf" if v > 0 else "-math.inf"))
    raise Unsupported(f"constant {type(v).__name__}")


def _num_type(v) -> str:
    """The representation of a number constant: the lattice's code of its type, "?" else."""
    return _NUMBER_CODES.get(type(v)) or "?"


def _dict_type(value: dict, span) -> str:
    types = {_num_type(v) for v in value.values()}
    if not value or "?" in types or not all(isinstance(k, (str, int)) and type(k) is not bool for k in value):
        raise Unsupported("dict other than a table of numbers", span)
    if len({type(k) for k in value}) != 1:
        raise Unsupported("dict with mixed key types", span)
    return _num_join(types)


@dataclass
class _Scope:
    prefix: str
    names: dict[str, str] = field(default_factory=dict)   # name -> generated identifier


# ------------------------------------------------------------------ from shapedsl.analysis.typeinfer's lattice
# The generator reads every variable's and return's type from shapedsl.analysis.typeinfer (infer_specialised,
# seeded with the argument kinds it compiles for); what it keeps is representation only: an
# int-or-float is "n" (a float, guarded), a string an enum index "S" (or "FS", an f-string's
# opaque placeholder, where a part name is all it can be), a frame of float fields "F".
def from_infer(t, what: str):
    """The codegen type representing values of infer type ``t`` (``what`` names them for the
    reason a function declines); None for NEVER (nothing is ever bound)."""
    from shapedsl.analysis import lattice as L
    if t == L.NEVER:
        return None
    if t == L.UNKNOWN:
        raise Unsupported(f"shapedsl.analysis.typeinfer cannot tell the type of {what}")
    simple = {L.INT: "i", L.FLOAT: "f", L.BOOL: "b", L.NONE: "N", L.STR: "S", L.PART: "P",
              L.FRAME: "Fn", L.FLOAT_FRAME: "F"}
    if t in simple:
        return simple[t]
    if t.kind == "union":
        if L.is_numeric(t):
            return "n" if L.FLOAT in t.members else "i"
        if all(m.kind == "CoordFrame" for m in t.members):
            return "Fn"
        raise Unsupported(f"{what} is {t} (shapedsl.analysis.typeinfer)")
    if t.kind == "list":
        if t.args[0] == L.NEVER:
            return EMPTY
        if t.args[0] == L.PART:
            return "L"
        return ("A", from_infer(t.args[0], f"an item of {what}"))
    if t.kind == "tuple":
        return ("T", tuple(from_infer(x, f"an item of {what}") for x in t.args))
    if t.kind == "dict" and L.is_numeric(t.args[1]):
        return "D:" + from_infer(t.args[1], f"a value of {what}")
    if t.kind == "function" and t.args:
        return ("FN", t.args[0])
    raise Unsupported(f"{what} is {t} (shapedsl.analysis.typeinfer)")


def to_infer(t):
    """The infer type of the values a codegen type represents (to seed a specialisation)."""
    from shapedsl.analysis import lattice as L
    simple = {"i": L.INT, "f": L.FLOAT, "n": L.NUMBER, "b": L.BOOL, "N": L.NONE, "S": L.STR, "E": L.STR,
              "FS": L.STR, "P": L.PART, "F": L.FLOAT_FRAME, "Fn": L.FRAME, "L": L.list_of(L.PART),
              EMPTY: L.list_of(L.NEVER)}
    if t in simple:
        return simple[t]
    if isinstance(t, tuple) and t[0] == "A":
        return L.list_of(to_infer(t[1]))
    if isinstance(t, tuple) and t[0] == "T":
        return L.Type("tuple", tuple(to_infer(x) for x in t[1]))
    if isinstance(t, tuple) and t[0] == "FN":
        return L.Type("function", (t[1],))
    if isinstance(t, str) and t.startswith("D:"):
        return L.Type("dict", (L.UNKNOWN, to_infer(t[2:])))
    return L.UNKNOWN


def opaque(t):
    """t with its strings opaque ("FS"): the representation of a variable an f-string reaches."""
    if t == "S":
        return "FS"
    if isinstance(t, tuple) and t[0] in ("A", "T"):
        return (t[0], tuple(opaque(x) for x in t[1])) if t[0] == "T" else ("A", opaque(t[1]))
    return t


class Opaque(Exception):
    """A variable represented as enum indices receives an f-string: regenerate it opaque."""

    def __init__(self, key: str):
        super().__init__(key)
        self.key = key


_SAME = {("E", "S"), ("S", "E"), ("S", "FS"), ("E", "FS"), ("F", "Fn"), ("b", "i")}


def store_convert(code: str, src, dst, key: str = "") -> str:
    """Convert a value of codegen type src to a variable (or return) of the declared type dst:
    only widening (int to int-or-float, a constant string to an opaque one, ...); a value the
    declared type cannot hold exactly declines."""
    if src == dst or dst is None:
        return code
    if src == EMPTY and (dst in ("L", EMPTY) or isinstance(dst, tuple) and dst[0] == "A"):
        return code
    if src == "FS" and dst in ("S", "E"):
        raise Opaque(key)
    if (src, dst) in _SAME:
        return conv(code, src, dst) if src == "b" else code
    if dst == "n" and src in ("i", "b", "f"):
        return conv(code, src, dst)
    if isinstance(src, tuple) and isinstance(dst, tuple) and src[0] == dst[0] == "T" and len(src[1]) == len(dst[1]):
        return "(" + "".join(store_convert(f"{code}[{k}]", s, d, key) + ", "
                             for k, (s, d) in enumerate(zip(src[1], dst[1]))) + ")"
    if isinstance(src, tuple) and isinstance(dst, tuple) and src[0] == dst[0] == "A" and opaque(src[1]) == dst[1]:
        return code                             # the same int64 items, read as opaque strings
    if isinstance(src, tuple) and isinstance(dst, tuple) and src[0] == dst[0] == "A" and dst[1] == "S" \
            and opaque(dst[1]) == src[1]:
        raise Opaque(key)
    raise Unsupported(f"a {src} value in {key.split(':', 1)[-1] or 'a value'} that shapedsl.analysis.typeinfer types as {dst}")
