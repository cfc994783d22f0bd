"""Geometry out: meshes, voxels, surface points, metrics, renders and cage deformation of the
parts that shape programs produce.  numpy is the only hard dependency; manifold3d (unions),
trimesh (mesh files), pillow (renders) and scipy (nearest neighbours) are imported when used,
with an install hint (``pip install "shapedsl[geometry]"``) when missing.  See docs/geometry.md.

The names below are loaded on first use (PEP 562), so ``import shapedsl.geometry.commands``
(what the CLI does at start-up) does not import numpy or any geometry module.
"""
from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # the same names, eagerly, for type checkers and IDEs
    from shapedsl.geometry._common import (DegeneratePartError, EmptyShapeError, GeometryError,  # noqa: F401
                                           GeometryInputError, MeshBooleanError, MissingDependencyError,
                                           PartCountMismatchError)
    from shapedsl.geometry.deform import deform_file, deform_mesh  # noqa: F401
    from shapedsl.geometry.io import (LoadedShape, Normalization, load_parts, load_shape, normalise,  # noqa: F401
                                      restore_scale)
    from shapedsl.geometry.mesh import UnionMesh, export, part_meshes, union_mesh  # noqa: F401
    from shapedsl.geometry.metrics import Metrics, chamfer_distance, compare, fscore, voxel_iou  # noqa: F401
    from shapedsl.geometry.points import sample_surface  # noqa: F401
    from shapedsl.geometry.render import render, render_image, render_seed_dir  # noqa: F401
    from shapedsl.geometry.voxels import voxelize  # noqa: F401

_EXPORTS = {
    "_common": ("DegeneratePartError", "EmptyShapeError", "GeometryError", "GeometryInputError",
                "MeshBooleanError", "MissingDependencyError", "PartCountMismatchError"),
    "deform": ("deform_file", "deform_mesh"),
    "io": ("LoadedShape", "Normalization", "load_parts", "load_shape", "normalise", "restore_scale"),
    "mesh": ("UnionMesh", "export", "part_meshes", "union_mesh"),
    "metrics": ("Metrics", "chamfer_distance", "compare", "fscore", "voxel_iou"),
    "points": ("sample_surface",),
    "render": ("render", "render_image", "render_seed_dir"),
    "voxels": ("voxelize",),
}
_WHERE = {name: module for module, names in _EXPORTS.items() for name in names}

__all__ = sorted(_WHERE)


def __getattr__(name: str) -> Any:
    module = _WHERE.get(name)
    if module is None:
        raise AttributeError(f"module 'shapedsl.geometry' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"shapedsl.geometry.{module}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
