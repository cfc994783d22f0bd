"""Run-time values of the built-in types: :class:`Part` and :class:`CoordFrame`.

Both are immutable values (no attribute can be written, by user code or anyone else), so a
library can never change a caller's frame or parts.  Equality is identity, as for the plain
classes of the ShapeLib prompts (compare ``as_tuple()`` for value equality).  Numbers are stored exactly as given
(an ``int`` stays an ``int``), as the CPython reference does.
"""
from __future__ import annotations

import math
from typing import Any, Optional

FIELDS = ("width", "height", "depth", "x_pos", "y_pos", "z_pos")


class _Box:
    __slots__ = FIELDS

    def __init__(self, width, height, depth, x_pos, y_pos, z_pos):
        for k, v in zip(FIELDS, (width, height, depth, x_pos, y_pos, z_pos)):
            object.__setattr__(self, k, v)

    def __setattr__(self, key, value):
        raise AttributeError(f"'{type(self).__name__}' object is read-only")

    def __delattr__(self, key):
        raise AttributeError(f"'{type(self).__name__}' object is read-only")

    @property
    def dimensions(self) -> tuple:
        return (self.width, self.height, self.depth)

    @property
    def position(self) -> tuple:
        return (self.x_pos, self.y_pos, self.z_pos)

    def as_tuple(self) -> tuple:
        return tuple(getattr(self, k) for k in FIELDS)

    def __reduce__(self):  # pickling for worker processes
        return (type(self)._rebuild, (self._state(),))

    def _state(self):
        return self.as_tuple()

    def __repr__(self) -> str:
        return f"{type(self).__name__}({', '.join(repr(v) for v in self.as_tuple())})"


class CoordFrame(_Box):
    """An axis-aligned frame: size (width, height, depth) along (x, y, z), centre position."""
    __slots__ = ()

    @classmethod
    def _rebuild(cls, state):
        return cls(*state)

    @property
    def min_corner(self) -> tuple[float, float, float]:
        return (self.x_pos - self.width / 2, self.y_pos - self.height / 2, self.z_pos - self.depth / 2)

    @property
    def max_corner(self) -> tuple[float, float, float]:
        return (self.x_pos + self.width / 2, self.y_pos + self.height / 2, self.z_pos + self.depth / 2)


class Part(_Box):
    """An axis-aligned cuboid part.  ``name`` is its label (``make_part`` keeps it) and
    ``origin`` names the library function whose call produced it (for colouring), or None.
    ``_valid`` (never visible to library code) is True only for a part the compiled path
    made and proved to be what ``shapedsl.backends.compiled.callplan.plain_parts`` accepts; else None."""
    __slots__ = ("name", "origin", "_valid")

    def __init__(self, width, height, depth, x_pos, y_pos, z_pos, name: Optional[str] = None,
                 origin: Optional[str] = None):
        super().__init__(width, height, depth, x_pos, y_pos, z_pos)
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "origin", origin)
        object.__setattr__(self, "_valid", None)

    @classmethod
    def _rebuild(cls, state):
        return cls(*state)

    def _state(self):
        return self.as_tuple() + (self.name, self.origin)

    def with_origin(self, origin: str) -> "Part":
        return Part(*self.as_tuple(), name=self.name, origin=origin)

    def __repr__(self) -> str:
        name = f", name={self.name!r}" if self.name is not None else ""
        return f"Part({', '.join(repr(v) for v in self.as_tuple())}{name})"

    def to_json(self) -> dict:
        return {"label": self.name, "function": self.origin,
                "center": [float(v) for v in self.position], "size": [float(v) for v in self.dimensions]}


ATTRIBUTES = {
    CoordFrame: frozenset(FIELDS + ("dimensions", "position")),
    Part: frozenset(FIELDS + ("dimensions", "position", "name")),
}


def bounding_frame(parts) -> CoordFrame:
    lo = [math.inf] * 3
    hi = [-math.inf] * 3
    for p in parts:
        for k, (c, s) in enumerate(zip(p.position, p.dimensions)):
            lo[k] = min(lo[k], c - s / 2)
            hi[k] = max(hi[k], c + s / 2)
    return CoordFrame(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2],
                      (lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2)


def is_number(v: Any) -> bool:
    return type(v) in (int, float)


# ----------------------------------------------------------------- fast construction
# One definition of how generated code (the compiled path, the jitted sampler's decoder) makes
# parts and frames, and when a part is marked valid.
_new = object.__new__
_SET = tuple(_Box.__dict__[k].__set__ for k in FIELDS)
_SET_NAME, _SET_ORIGIN, _SET_VALID = (Part.__dict__[k].__set__ for k in ("name", "origin", "_valid"))
_INF = float("inf")


def _new_part(w, h, d, x, y, z, name, origin, floats=False, _new=_new, _Part=Part, _sw=_SET[0], _sh=_SET[1],
              _sd=_SET[2], _sx=_SET[3], _sy=_SET[4], _sz=_SET[5], _sn=_SET_NAME, _so=_SET_ORIGIN,
              _sv=_SET_VALID, _INF=_INF) -> Part:
    """``Part(w, h, d, x, y, z, name=name, origin=origin)``, without the generic __init__ (the
    slot setters bound as defaults: a part costs about a microsecond, most of it these calls).
    ``floats``: the generated code knows the six fields are floats and the name None or a str;
    the part is then marked valid when its sizes are positive and all is finite, so
    ``plain_parts`` need not look at it again."""
    p = _new(_Part)
    _sw(p, w)
    _sh(p, h)
    _sd(p, d)
    _sx(p, x)
    _sy(p, y)
    _sz(p, z)
    _sn(p, name)
    _so(p, origin)
    _sv(p, True if floats and w > 0.0 and h > 0.0 and d > 0.0 and -_INF < w + h + d + x + y + z < _INF else None)
    return p


def _new_frame(w, h, d, x, y, z, _new=_new, _CF=CoordFrame, _sw=_SET[0], _sh=_SET[1], _sd=_SET[2],
               _sx=_SET[3], _sy=_SET[4], _sz=_SET[5]) -> CoordFrame:
    f = _new(_CF)
    _sw(f, w)
    _sh(f, h)
    _sd(f, d)
    _sx(f, x)
    _sy(f, y)
    _sz(f, z)
    return f
