"""One box layout (shapedsl.boxes) and one normalisation rule of each kind (the seed format's,
and the unit box), shared by geometry, the seed importers, validation, evaluation and the
recognition networks."""
from __future__ import annotations

import ast
import math
from pathlib import Path

import numpy as np
import pytest

from shapedsl import boxes, values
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
    assert boxes.FIELDS is values.FIELDS == ("width", "height", "depth", "x_pos", "y_pos", "z_pos")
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


# ------------------------------------------------------------ the unit box, once
def test_unit_box_centres_the_bounding_box_and_scales_its_longest_side():
    center, scale = boxes.unit_box([0.0, -1.0, 2.0], [4.0, 1.0, 3.0], side=2.0)
    assert center.tolist() == [2.0, 0.0, 2.5] and scale == 0.5
    rows = boxes.transform(boxes.from_parts(CROSS), *boxes.unit_box(*boxes.envelope(boxes.from_parts(CROSS))))
    lo, hi = boxes.envelope(rows)
    assert (hi - lo).max() == 1.0 and np.allclose((lo + hi) / 2, 0)
    back = boxes.untransform(rows, *boxes.unit_box(*boxes.envelope(boxes.from_parts(CROSS))))
    assert np.allclose(back, boxes.from_parts(CROSS))


def test_evaluation_and_the_networks_read_the_one_unit_box():
    from shapedsl.evaluate.metrics import unit_box
    from shapedsl.trainer.config import Config
    from shapedsl.trainer.data import NETWORK_SIDE, normalised_boxes
    from shapedsl.trainer.unstructured import _norm_parts, parts_target
    parts = [Part(0.4, 0.1, 0.3, 1.0, 2.0, -1.0, name="seat"), Part(0.05, 0.6, 0.05, 0.8, 1.7, -1.1)]
    rows = boxes.from_parts(parts)
    center, scale = boxes.unit_box(*boxes.envelope(rows))
    assert np.array_equal(boxes.from_parts(unit_box(parts, parts)), boxes.transform(rows, center, scale))
    # the cuboid network's input and the voxel / point networks' target: one frame, side 2
    net, _, _ = normalised_boxes(parts)
    target = parts_target(parts, Config(modality="voxels", voxel_resolution=8))
    want = boxes.transform(rows, center, NETWORK_SIDE * scale)
    assert target["scale"] == NETWORK_SIDE * scale and np.array_equal(target["centre"], center)
    assert sorted(map(tuple, net.tolist())) == sorted(map(tuple, want.tolist()))
    assert np.array_equal(boxes.from_parts(_norm_parts(parts, target["centre"], target["scale"])), want)


# ---------------------------------------------- the (n, 6) layout, written once
SIX = boxes.FIELDS
#: The one conversion of the seed format's box (centre, size) to a Part.
ALLOWED = {("shapedsl/seeds/importers.py", "part")}


def _function_of(node: ast.AST, parents: dict) -> str:
    while node in parents:
        node = parents[node]
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            return node.name
    return "<module>"


def layout_by_hand(source: str) -> list[tuple[str, str]]:
    """``(function, what)`` for each place that spells the Part layout out instead of calling
    shapedsl.boxes: the six field names as a literal, rows built from ``as_tuple()``, a Part
    made from ``*size, *centre`` or field by field (three or more of its fields read), and a
    unit-box scale ``CONST / max(...)`` worked out by hand."""
    tree = ast.parse(source)
    parents = {child: node for node in ast.walk(tree) for child in ast.iter_child_nodes(node)}
    found = []
    for n in ast.walk(tree):
        what = None
        if isinstance(n, ast.Tuple) and [getattr(e, "value", None) for e in n.elts[:3]] == list(SIX[:3]):
            what = "the field names"
        elif isinstance(n, ast.Call):
            name = n.func.attr if isinstance(n.func, ast.Attribute) else getattr(n.func, "id", None)
            first = n.args[0] if n.args else None
            if name in ("array", "asarray") and isinstance(first, (ast.ListComp, ast.GeneratorExp)) \
                    and isinstance(first.elt, ast.Call) and getattr(first.elt.func, "attr", None) == "as_tuple":
                what = "rows from as_tuple()"
            elif name == "Part":
                starred = [next((x.attr for x in ast.walk(a.value) if isinstance(x, ast.Attribute)
                                 and x.attr in ("dimensions", "position", "size", "center")), None)
                           for a in n.args if isinstance(a, ast.Starred)]
                read = {a.attr for a in ast.walk(n) if isinstance(a, ast.Attribute) and a.attr in SIX}
                if starred[:2] in (["dimensions", "position"], ["size", "center"]) or len(read) >= 3:
                    what = "a Part field by field"
        elif isinstance(n, ast.BinOp) and isinstance(n.op, ast.Div) and isinstance(n.left, ast.Constant) \
                and any(isinstance(c, ast.Call) and getattr(c.func, "id", getattr(c.func, "attr", None)) == "max"
                        for c in ast.walk(n.right)):
            what = "a unit-box scale"
        if what:
            found.append((_function_of(n, parents), what))
    return found


#: The copies this test replaced, as they were written (each must be found).
REMOVED = [
    "def boxes_of(parts):\n    return np.array([p.as_tuple() for p in parts], dtype=np.float64).reshape(-1, 6)\n",
    "def _norm_parts(parts, centre, scale):\n    return [Part(*(np.array(p.dimensions) * scale),"
    " *((np.array(p.position) - centre) * scale)) for p in parts]\n",
    "def _held_out(shape):\n    return tuple(Part(*p.size, *p.center, name=p.label) for p in shape.parts)\n",
    "def restore_scale(parts, s, cx, cy, cz):\n    return [Part(p.width / s, p.height / s, p.depth / s,"
    " p.x_pos / s + cx, p.y_pos / s + cy, p.z_pos / s + cz) for p in parts]\n",
    "def _normaliser(lo, hi):\n    return (lo + hi) / 2, 2.0 / float(max(hi - lo))\n",
    "def unit_box(lo, hi):\n    return (lo + hi) / 2, 1.0 / float((hi - lo).max())\n",
    "FIELDS = ('width', 'height', 'depth', 'x_pos', 'y_pos', 'z_pos')\n",
]


def test_the_scan_finds_every_copy_it_replaced():
    assert all(layout_by_hand(src) for src in REMOVED)
    assert layout_by_hand("def f(parts):\n    return boxes.to_parts(boxes.from_parts(parts))\n") == []
    assert layout_by_hand("def mean(total, count):\n    return total / max(count, 1)\n") == []


def test_no_module_spells_the_layout_out():
    """Anywhere in the package (values.py defines FIELDS, boxes.py the layout)."""
    files = [p for p in sorted((ROOT / "shapedsl").rglob("*.py"))
             if p.relative_to(ROOT).as_posix() not in ("shapedsl/values.py", "shapedsl/boxes.py")]
    assert len(files) > 100
    found = [(rel, fn, what) for p in files for fn, what in layout_by_hand(p.read_text(encoding="utf-8"))
             if ((rel := p.relative_to(ROOT).as_posix()), fn) not in ALLOWED]
    assert found == []
