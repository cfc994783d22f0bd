"""Shared plumbing of the geometry stage: its errors, optional-dependency imports, validation of
parts into a box array.

Every error here is a :class:`~shapedsl.diagnostics.ShapeDSLError`, so the ``shapedsl`` command
prints its message and exits 1 without a traceback.
"""
from __future__ import annotations

import importlib
from types import ModuleType
from typing import Any, Sequence

import numpy as np

from shapedsl.boxes import SIZE, bounds, row
from shapedsl.diagnostics import ShapeDSLError

#: How to install what the geometry stage needs beyond the core dependencies.
INSTALL_HINT = 'pip install "shapedsl[geometry]"'

_PACKAGES = {"manifold3d": "manifold3d", "trimesh": "trimesh", "PIL": "pillow", "scipy": "scipy"}


class GeometryError(ShapeDSLError):
    """Base of every error of the geometry stage."""


class EmptyShapeError(GeometryError):
    """A shape (program output, parts file) has no parts, so there is no geometry to make."""


class DegeneratePartError(GeometryError):
    """A part has a size <= 0 or a non-finite number, so it bounds no volume."""


class PartCountMismatchError(GeometryError):
    """Two executions that must correspond part by part have different part counts."""


class GeometryInputError(GeometryError):
    """An input file (parts JSON, seed shape, mesh) cannot be read or is malformed."""


class MissingDependencyError(GeometryError):
    """An optional dependency of the geometry stage is not installed."""


class MeshBooleanError(GeometryError):
    """The mesh boolean (manifold3d) failed or crashed."""


def require(module: str, purpose: str) -> ModuleType:
    """Import an optional dependency, or raise :class:`MissingDependencyError` with an install hint."""
    try:
        return importlib.import_module(module)
    except ImportError as exc:
        package = _PACKAGES.get(module.split(".")[0], module)
        raise MissingDependencyError(
            f"{purpose} needs the '{package}' package, which is not installed ({exc}); "
            f"install it with: {INSTALL_HINT}") from None


def part_name(part: Any, index: int) -> str:
    """How messages name a part: its index and, when it has one, its label."""
    label = getattr(part, "name", None)
    return f"part {index}" + (f" ('{label}')" if label else "")


def part_boxes(parts: Sequence[Any], what: str = "shape") -> np.ndarray:
    """Validate ``parts`` and return them as an ``(n, 6)`` float64 box array in the one layout
    of :mod:`shapedsl.boxes` (``(width, height, depth, x_pos, y_pos, z_pos)``: size, then centre).

    Raises :class:`EmptyShapeError` for no parts and :class:`DegeneratePartError` for a size
    <= 0 or a non-finite number (naming the first bad part).
    """
    parts = list(parts)
    if not parts:
        raise EmptyShapeError(f"{what} has no parts: there is no geometry to make")
    rows = np.empty((len(parts), 6), dtype=np.float64)
    for i, p in enumerate(parts):
        try:
            rows[i] = row(p)
        except (AttributeError, TypeError, ValueError):
            raise GeometryInputError(f"{what}: item {i} is a {type(p).__name__}, not a Part "
                                     "with numeric sizes and position") from None
    bad = ~np.isfinite(rows).all(axis=1)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise DegeneratePartError(f"{what}: {part_name(parts[i], i)} has a non-finite size or "
                                  f"position {tuple(rows[i])}")
    flat = (rows[:, SIZE] <= 0).any(axis=1)
    if flat.any():
        i = int(np.flatnonzero(flat)[0])
        w, h, d = rows[i, SIZE]
        raise DegeneratePartError(f"{what}: {part_name(parts[i], i)} is degenerate: size "
                                  f"(width, height, depth) = ({w:g}, {h:g}, {d:g}); every size must be > 0"
                                  + (f" ({int(flat.sum()) - 1} more degenerate parts)" if flat.sum() > 1 else ""))
    return rows


box_bounds = bounds  # per-box min and max corners, each (n, 3)


