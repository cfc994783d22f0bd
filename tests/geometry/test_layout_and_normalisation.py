"""One box layout (shapedsl.boxes) and one normalisation rule, shared by geometry, the seed
importers and validation."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from shapedsl import boxes
from shapedsl.geometry import normalise
from shapedsl.geometry._common import part_boxes
from shapedsl.seeds import importers
from shapedsl.seeds.importers import SeedPart
from shapedsl.validate import metric
from shapedsl.validate.seeddir import load_seed_dir
from shapedsl.values import Part

ROOT = Path(__file__).resolve().parents[2]

# a cross: the bounding-box corner (1.5, 1.5, 0.1) is far from every part corner
CROSS = [Part(3.0, 0.2, 0.2, 0, 0, 0, name="bar"), Part(0.2, 3.0, 0.2, 0, 0, 0, name="post")]


def test_layout_is_parts_field_order():
    assert boxes.FIELDS == ("width", "height", "depth", "x_pos", "y_pos", "z_pos")
    p = Part(1, 2, 3, 4, 5, 6)
    row = part_boxes([p])[0]
    assert tuple(row) == p.as_tuple() == (1, 2, 3, 4, 5, 6)
    assert tuple(row[boxes.SIZE]) == p.dimensions and tuple(row[boxes.CENTER]) == p.position
    lo, hi = boxes.bounds(row[None])
    assert lo.tolist() == [[3.5, 4.0, 4.5]] and hi.tolist() == [[4.5, 6.0, 7.5]]


def test_geometry_and_validation_read_a_seed_shape_into_the_same_array():
    seed = load_seed_dir(ROOT / "examples" / "chair")
    shape = next(iter(seed.shapes.values()))
    assert np.array_equal(shape.boxes, part_boxes(shape.parts))
    # the corner distance of validation reads the same layout: a box against itself is 0
    assert metric.match_reference(shape.boxes, shape.boxes) == 0.0
    assert metric.match(part_boxes(shape.parts), shape.boxes) == 0.0


def test_one_normalisation_for_geometry_and_importers():
    parts, norm = normalise(CROSS)
    seed_parts, centre, scale = importers.normalise(
        [SeedPart(p.name, p.position, p.dimensions) for p in CROSS], ndigits=None)
    # the documented rule: farthest part corner at radius 1 (not the bounding-box corner)
    assert scale == pytest.approx(1 / math.hypot(1.5, 0.1, 0.1))
    assert norm.scale == scale and norm.center == centre
    for a, b in zip(parts, seed_parts):
        assert a.position == pytest.approx(b.center, abs=1e-15)
        assert a.dimensions == pytest.approx(b.size, abs=1e-15)
    corners = [np.abs(np.array(p.position)) + np.array(p.dimensions) / 2 for p in parts]
    assert max(float(np.linalg.norm(c)) for c in corners) == pytest.approx(1.0)


def test_normalise_rejects_nothing_to_normalise():
    from shapedsl.geometry import EmptyShapeError
    with pytest.raises(EmptyShapeError):
        normalise([])
    with pytest.raises(ValueError):
        importers.normalise([])
