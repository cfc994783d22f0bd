"""A small software rasteriser for axis-aligned boxes: orthographic three-quarter view,
per-pixel depth buffer, Lambert shading and outlines.  numpy only; no GL, display or GPU.

Why a depth buffer and not the painter's algorithm: parts of shape programs interpenetrate
all the time (legs into seats, collars into poles), and for interpenetrating boxes no order of
whole faces draws correctly; a per-pixel ray-box (slab) test is exact, vectorised per box over
its screen rectangle, and costs about the same.

The camera looks at the shape from the front (+z), right (+x) and above (+y), ``yaw`` degrees
around the vertical axis and ``pitch`` degrees above the horizon: y is up on screen and +z
comes toward the viewer, so the visible faces of a box are its +x, +y and +z faces.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from shapedsl.geometry._common import box_bounds

YAW_DEG = 35.0
PITCH_DEG = 25.0
#: Direction toward the light (normalised below): top brightest, then front, then side.
LIGHT = (0.3, 1.0, 0.65)
AMBIENT = 0.38
OUTLINE = np.array([45, 45, 45], dtype=np.float64)


@dataclass(frozen=True)
class Camera:
    """Orthographic camera: ``right``, ``up`` span the screen, ``toward`` points at the viewer."""

    right: np.ndarray
    up: np.ndarray
    toward: np.ndarray

    @staticmethod
    def three_quarter(yaw: float = YAW_DEG, pitch: float = PITCH_DEG) -> "Camera":
        a, b = math.radians(yaw), math.radians(pitch)
        toward = np.array([math.sin(a) * math.cos(b), math.sin(b), math.cos(a) * math.cos(b)])
        d = -toward
        right = np.cross(d, [0.0, 1.0, 0.0])
        right /= np.linalg.norm(right)
        return Camera(right, np.cross(right, d), toward)

    def project(self, points: np.ndarray) -> np.ndarray:
        """Screen coordinates ``(..., 2)`` (x right, y up) of world points ``(..., 3)``."""
        return np.stack([points @ self.right, points @ self.up], axis=-1)


@dataclass(frozen=True)
class View:
    """Where the camera's screen plane lands in an image of ``width`` x ``height`` pixels:
    screen point ``center`` is the image centre and one world unit is ``scale`` pixels."""

    camera: Camera
    center: tuple[float, float]
    scale: float
    width: int
    height: int

    def scaled(self, factor: int) -> "View":
        return View(self.camera, self.center, self.scale * factor, self.width * factor, self.height * factor)


def box_corners(boxes: np.ndarray) -> np.ndarray:
    """``(n, 8, 3)`` corners of ``(n, 6)`` boxes."""
    lo, hi = box_bounds(boxes)
    bits = np.array([[(k >> 2) & 1, (k >> 1) & 1, k & 1] for k in range(8)], dtype=bool)
    return np.where(bits[None], hi[:, None, :], lo[:, None, :])


def fit_view(box_sets: Sequence[np.ndarray], width: int, height: int, margin: float = 0.06,
             camera: Camera | None = None) -> View:
    """A view that fits every box of every set (one scale and centre for all of them, so
    panels drawn with it are directly comparable)."""
    camera = camera or Camera.three_quarter()
    pts = np.concatenate([camera.project(box_corners(b).reshape(-1, 3)) for b in box_sets])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    extent = np.maximum(hi - lo, 1e-12)
    scale = min(width * (1 - 2 * margin) / extent[0], height * (1 - 2 * margin) / extent[1])
    mid = (lo + hi) / 2
    return View(camera, (float(mid[0]), float(mid[1])), float(scale), int(width), int(height))


def rasterise(boxes: np.ndarray, view: View) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Depth buffer of the boxes: per pixel the ray parameter of the nearest hit (inf where
    none; smaller is nearer), the index of the box hit (-1 where none) and the axis (0, 1, 2)
    of the face hit (its +x, +y or +z face)."""
    H, W = view.height, view.width
    depth = np.full((H, W), np.inf)
    owner = np.full((H, W), -1, dtype=np.int64)
    face = np.full((H, W), -1, dtype=np.int8)
    cam = view.camera
    d = -cam.toward
    lo, hi = box_bounds(boxes)
    screen = cam.project(box_corners(boxes))          # (n, 8, 2)
    px_lo = (screen[..., 0].min(axis=1) - view.center[0]) * view.scale + W / 2
    px_hi = (screen[..., 0].max(axis=1) - view.center[0]) * view.scale + W / 2
    py_lo = (view.center[1] - screen[..., 1].max(axis=1)) * view.scale + H / 2
    py_hi = (view.center[1] - screen[..., 1].min(axis=1)) * view.scale + H / 2
    j0 = np.clip(np.floor(px_lo - 0.5), 0, W).astype(int)
    j1 = np.clip(np.ceil(px_hi + 0.5), 0, W).astype(int)
    i0 = np.clip(np.floor(py_lo - 0.5), 0, H).astype(int)
    i1 = np.clip(np.ceil(py_hi + 0.5), 0, H).astype(int)
    for k in range(len(boxes)):
        if j1[k] <= j0[k] or i1[k] <= i0[k]:
            continue
        sx = view.center[0] + (np.arange(j0[k], j1[k]) + 0.5 - W / 2) / view.scale
        sy = view.center[1] - (np.arange(i0[k], i1[k]) + 0.5 - H / 2) / view.scale
        origin = sy[:, None, None] * cam.up + sx[None, :, None] * cam.right   # (h, w, 3)
        t1 = (lo[k] - origin) / d
        t2 = (hi[k] - origin) / d
        tmin = np.minimum(t1, t2)
        near = tmin.max(axis=2)
        far = np.maximum(t1, t2).min(axis=2)
        block = depth[i0[k]:i1[k], j0[k]:j1[k]]
        hit = (near <= far) & (near < block)
        if not hit.any():
            continue
        block[hit] = near[hit]
        owner[i0[k]:i1[k], j0[k]:j1[k]][hit] = k
        face[i0[k]:i1[k], j0[k]:j1[k]][hit] = tmin.argmax(axis=2)[hit]
    return depth, owner, face


def shade(owner: np.ndarray, face: np.ndarray, colours: np.ndarray,
          background: tuple[int, int, int] = (255, 255, 255)) -> np.ndarray:
    """An ``(H, W, 3)`` uint8 image: Lambert-shaded box colours, outlines where the box or the
    face changes between neighbouring pixels (silhouettes, box edges, intersections).  Both
    pixels of a differing pair are marked, so outlines are two pixels wide before any
    downsampling."""
    light = np.asarray(LIGHT, dtype=np.float64)
    light /= np.linalg.norm(light)
    factor = AMBIENT + (1 - AMBIENT) * np.clip(light, 0, None)     # the +x, +y, +z faces
    img = np.empty(owner.shape + (3,), dtype=np.float64)
    img[:] = background
    hit = owner >= 0
    img[hit] = colours[owner[hit]] * factor[face[hit]][:, None]
    key = np.where(hit, owner * 3 + face, -1)
    edge = np.zeros(owner.shape, dtype=bool)
    diff_x = key[:, 1:] != key[:, :-1]
    diff_y = key[1:, :] != key[:-1, :]
    edge[:, 1:] |= diff_x
    edge[:, :-1] |= diff_x
    edge[1:, :] |= diff_y
    edge[:-1, :] |= diff_y
    img[edge] = OUTLINE
    return np.clip(img, 0, 255).astype(np.uint8)
