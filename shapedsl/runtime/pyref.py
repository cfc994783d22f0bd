"""CPython reference for the default ops, for differential tests and for users who want to run
a library in plain Python.  ``namespace()`` returns globals in which a shapedsl library runs
under CPython exactly as the language defines it; the prelude is the DSL's own stdlib file.
"""
from __future__ import annotations

import math
import random
import typing

from shapedsl.stdlib import prelude_source
from shapedsl.values import FIELDS as _FIELDS


def _make_classes():
    """Part and CoordFrame as CPython classes; each call makes new class objects, so that a
    run that is given its own cannot reach (let alone change) another run's."""
    class _Box:
        __slots__ = _FIELDS

        def __init__(self, width, height, depth, x_pos, y_pos, z_pos):
            for k, v in zip(_FIELDS, (width, height, depth, x_pos, y_pos, z_pos)):
                object.__setattr__(self, k, v)

        def __setattr__(self, key, value):
            raise AttributeError(f"{type(self).__name__} is read-only")

        @property
        def dimensions(self):
            return (self.width, self.height, self.depth)

        @property
        def position(self):
            return (self.x_pos, self.y_pos, self.z_pos)

        def __repr__(self):
            vals = ", ".join(repr(getattr(self, k)) for k in _FIELDS)
            return f"{type(self).__name__}({vals})"

    class Part(_Box):
        __slots__ = ("name",)

        def __init__(self, width, height, depth, x_pos, y_pos, z_pos, name=None):
            super().__init__(width, height, depth, x_pos, y_pos, z_pos)
            object.__setattr__(self, "name", name)

        def __repr__(self):
            vals = ", ".join(repr(getattr(self, k)) for k in _FIELDS)
            name = f", name={self.name!r}" if self.name is not None else ""
            return f"Part({vals}{name})"


    class CoordFrame(_Box):
        __slots__ = ()

    return Part, CoordFrame


Part, CoordFrame = _make_classes()


def namespace(fresh_classes: bool = False) -> dict:
    """Fresh globals with Part, CoordFrame, make_part, group_parts, List, math, random
    (``fresh_classes``: Part and CoordFrame made for these globals alone)."""
    part, frame = _make_classes() if fresh_classes else (Part, CoordFrame)
    ns: dict = {"Part": part, "CoordFrame": frame, "__name__": "shapedsl_library"}
    exec(compile(prelude_source(), "<prelude>", "exec"), ns)
    ns.update({"math": math, "random": random, "List": typing.List})
    return ns
