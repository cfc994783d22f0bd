"""Geometry out: meshes, voxels, surface points, metrics, renders and cage deformation of the
parts that shape programs produce.  numpy is the only hard dependency; manifold3d (unions),
trimesh (mesh files), pillow (renders) and scipy (nearest neighbours) are imported when used,
with an install hint (``pip install "shapedsl[geometry]"``) when missing.  See docs/geometry.md.
"""
from shapedsl.geometry._common import (DegeneratePartError, EmptyShapeError, GeometryError,
                                       GeometryInputError, MeshBooleanError, MissingDependencyError,
                                       PartCountMismatchError)
from shapedsl.geometry.deform import deform_file, deform_mesh
from shapedsl.geometry.io import LoadedShape, Normalization, load_parts, load_shape, normalise, restore_scale
from shapedsl.geometry.mesh import UnionMesh, export, part_meshes, union_mesh
from shapedsl.geometry.metrics import Metrics, chamfer_distance, compare, fscore, voxel_iou
from shapedsl.geometry.points import sample_surface
from shapedsl.geometry.render import render, render_image, render_seed_dir
from shapedsl.geometry.voxels import voxelize

__all__ = [
    "DegeneratePartError", "EmptyShapeError", "GeometryError", "GeometryInputError", "LoadedShape",
    "MeshBooleanError", "Metrics", "MissingDependencyError", "Normalization", "PartCountMismatchError",
    "UnionMesh", "chamfer_distance", "compare", "deform_file", "deform_mesh", "export", "fscore",
    "load_parts", "load_shape", "normalise", "part_meshes", "render", "render_image", "render_seed_dir",
    "restore_scale", "sample_surface", "union_mesh", "voxel_iou", "voxelize",
]
