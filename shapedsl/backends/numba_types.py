"""The type lattice of the numba code generator: int ``i``, float ``f``, number ``n``
(int-or-float whose Python type depends on the data), bool ``b``, string constant ``S``, enum
index ``E``, part ``P``, part list ``L``, frame ``F``, tuples ``("T", items)`` and lists
``("A", item)``; how they join, convert and map to numba types."""
from __future__ import annotations

from dataclasses import dataclass, field

NUM = ("i", "f", "n", "b")


class Unsupported(Exception):
    def __init__(self, what: str, span=None):
        super().__init__(what + (f" (line {span.line})" if span is not None else ""))
        self.what, self.span = what, span


EMPTY = ("A", None)          # `[]` before anything is appended: joins with any list type


def join(a, b):
    if a is None or a == b:
        return b
    if a == EMPTY and (b == "L" or isinstance(b, tuple) and b[0] == "A"):
        return b
    if b == EMPTY and (a == "L" or isinstance(a, tuple) and a[0] == "A"):
        return a
    if a in NUM and b in NUM:
        if {a, b} <= {"i", "b"}:
            return "i"
        return "n"
    raise Unsupported(f"a variable holds both {a} and {b} values")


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


def join_elem(a, b):
    """Element types of one list: numbers join; tuples join elementwise; others must agree."""
    if a is None:
        return b
    if isinstance(a, tuple) and isinstance(b, tuple) and a[0] == b[0] == "T" and len(a[1]) == len(b[1]):
        return ("T", tuple(join_elem(x, y) for x, y in zip(a[1], b[1])))
    if a in ("S", "E") and b in ("S", "E"):
        return "S"
    return join(a, b)


def convert(code: str, src, dst) -> str:
    """Convert a value to a (possibly compound) joined type."""
    if src == dst or src == EMPTY or dst is None:
        return code
    if src in NUM and dst in NUM:
        return conv(code, src, dst)
    if src in ("S", "E") and dst in ("S", "E"):
        return code
    if isinstance(src, tuple) and isinstance(dst, tuple) and src[0] == dst[0] == "T":
        return "(" + "".join(convert(f"{code}[{k}]", s, d) + ", " for k, (s, d) in enumerate(zip(src[1], dst[1]))) + ")"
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
    return {bool: "b", int: "i", float: "f"}.get(type(v)) or "?"


def _dict_type(value: dict, span) -> str:
    types = {_num_type(v) for v in value.values()}
    if not value or "?" in types or not all(isinstance(k, (str, int)) and type(k) is not bool for k in value):
        raise Unsupported("dict other than a table of numbers", span)
    if len({type(k) for k in value}) != 1:
        raise Unsupported("dict with mixed key types", span)
    t = None
    for x in types:
        t = join(t, x)
    return t


@dataclass
class _Scope:
    prefix: str
    names: dict[str, str] = field(default_factory=dict)   # name -> generated identifier
