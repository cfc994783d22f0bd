"""The frame a mesh file is written in: which axis is up, the length unit, a scale.

shapedsl's coordinates are y up, +z front, x left to right, and one coordinate unit is read as
one metre (glTF's convention; a normalised shape then has radius 1 m, furniture scale).  A file
frame maps them to what is written: ``file = R(up) @ (coordinates * scale) / metres(units)``,
where ``R("z")`` turns y-up into z-up by a rotation of +90 degrees about x (``(x, y, z) ->
(x, -z, y)``: the front faces -y, as in Blender and slicers) and ``R("y")`` is the identity.
A rotation and a positive scale keep every triangle's winding, so closed outward-oriented
meshes stay so.

Defaults per format (:func:`output_frame`): 3MF is z up in millimetres (the 3MF
specification's build platform is z up; millimetre is its default unit and what slicers
expect); STL, OBJ and PLY are y up in metres (numbers unchanged), with ``up``/``units`` to
change them; glTF/GLB are y up in metres by their specification, so only ``scale`` applies.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

#: 3MF's unit names and their length in metres.
UNITS = {"micron": 1e-6, "millimeter": 1e-3, "centimeter": 1e-2, "inch": 0.0254, "foot": 0.3048,
         "meter": 1.0}
#: Short and British spellings accepted for :data:`UNITS`.
UNIT_ALIASES = {"um": "micron", "mm": "millimeter", "millimetre": "millimeter", "cm": "centimeter",
                "centimetre": "centimeter", "in": "inch", "ft": "foot", "m": "meter", "metre": "meter"}
UPS = ("y", "z")
#: Formats whose specification fixes the frame (y up, metres).
FIXED_FRAME = ("glb", "gltf")

_Z_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


@dataclass(frozen=True)
class FileFrame:
    """``up`` ("y" or "z"), ``units`` (a key of :data:`UNITS`) and ``scale`` (> 0)."""

    up: str = "y"
    units: str = "meter"
    scale: float = 1.0

    @property
    def matrix(self) -> np.ndarray:
        """The 3x3 map from shapedsl coordinates to file coordinates."""
        rotation = _Z_UP if self.up == "z" else np.eye(3)
        return rotation * (self.scale / UNITS[self.units])

    @property
    def is_identity(self) -> bool:
        return self.up == "y" and self.scale / UNITS[self.units] == 1.0

    def to_file(self, vertices: np.ndarray) -> np.ndarray:
        """``(V, 3)`` shapedsl coordinates in this file frame."""
        v = np.asarray(vertices, dtype=np.float64)
        return v if self.is_identity else v @ self.matrix.T

    def from_file(self, vertices: np.ndarray) -> np.ndarray:
        """``(V, 3)`` file coordinates back in shapedsl's frame (the inverse of :meth:`to_file`)."""
        v = np.asarray(vertices, dtype=np.float64)
        return v if self.is_identity else v @ np.linalg.inv(self.matrix).T


def unit_name(units: str) -> str:
    """The 3MF name of a unit or its alias; ValueError naming the choices otherwise."""
    name = UNIT_ALIASES.get(units.lower(), units.lower())
    if name not in UNITS:
        raise ValueError(f"unknown unit {units!r} (use one of: {', '.join(UNITS)}, or "
                         f"{', '.join(UNIT_ALIASES)})")
    return name


def output_frame(fmt: str, up: Optional[str] = None, units: Optional[str] = None,
                 scale: float = 1.0) -> FileFrame:
    """The frame a ``fmt`` file is written in: the format's default (module doc-string) for
    every argument left None.  ValueError for an unknown value, a scale that is not a positive
    finite number, or an up/unit other than glTF's own for glb/gltf."""
    if isinstance(scale, bool) or not isinstance(scale, (int, float)) or not math.isfinite(scale) \
            or scale <= 0:
        raise ValueError(f"scale must be a positive finite number, got {scale!r}")
    if up is not None and up not in UPS:
        raise ValueError(f"up must be one of {', '.join(UPS)}, got {up!r}")
    name = None if units is None else unit_name(units)
    if fmt in FIXED_FRAME:
        if (up or "y") != "y" or (name or "meter") != "meter":
            raise ValueError(f"{fmt} files are y up in metres by the glTF specification; "
                             "only the scale can change")
        return FileFrame("y", "meter", float(scale))
    if fmt == "3mf":
        return FileFrame(up or "z", name or "millimeter", float(scale))
    return FileFrame(up or "y", name or "meter", float(scale))


__all__ = ["FIXED_FRAME", "FileFrame", "UNITS", "UNIT_ALIASES", "UPS", "output_frame", "unit_name"]
