"""Renders: not blank, oriented (y up, +z toward the viewer, +x to the right), comparable
panels, palettes, and the seed sheet."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from shapedsl.geometry import EmptyShapeError, GeometryError, GeometryInputError, render, render_image, render_seed_dir
from shapedsl.geometry.io import load_parts
from shapedsl.geometry.palette import GREY, palette_for
from shapedsl.values import Part

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

Image = pytest.importorskip("PIL.Image")


def ink(img) -> np.ndarray:
    """Mask of pixels that are not (near) white."""
    return np.asarray((np.asarray(img.convert("RGB")).astype(int) < 245).any(axis=2))


def centroid(mask):
    ys, xs = np.nonzero(mask)
    return xs.mean(), ys.mean()


def colour_mask(img, rgb, tol=60):
    a = np.asarray(img.convert("RGB")).astype(int)
    return (np.abs(a - np.array(rgb)) < tol).all(axis=2) & ~((a > 240).all(axis=2))


def shaded_mask(img, rgb, tol=8):
    """Pixels showing ``rgb`` on one of the three visible faces (each shaded by its own factor)."""
    from shapedsl.geometry.raster import AMBIENT, LIGHT
    light = np.array(LIGHT) / np.linalg.norm(LIGHT)
    a = np.asarray(img.convert("RGB")).astype(float)
    mask = np.zeros(a.shape[:2], dtype=bool)
    for f in AMBIENT + (1 - AMBIENT) * light:
        mask |= (np.abs(a - np.array(rgb) * f) <= tol).all(axis=2)
    return mask


def test_known_program_is_not_blank(tmp_path):
    parts = load_parts(EXAMPLES / "lamp" / "programs" / "lamp_a02.py")
    path = render(parts, tmp_path / "lamp.png")
    img = Image.open(path)
    assert img.format == "PNG" and img.width == 512
    shape_area = ink(img.crop((0, 0, 512, 512))).mean()
    assert 0.03 < shape_area < 0.6
    colours = {tuple(c) for c in np.asarray(img.convert("RGB")).reshape(-1, 3)[::7]}
    assert len(colours) > 20                                   # shading, several functions, outlines


def test_orientation(tmp_path):
    red, blue = Part(0.4, 0.4, 0.4, 0, 0.6, 0, origin="up"), Part(0.4, 0.4, 0.4, 0, -0.6, 0, origin="down")
    pal = palette_for(["up", "down"])
    img = render_image([red, blue], legend=False, size=200)
    assert centroid(colour_mask(img, pal["up"]))[1] < centroid(colour_mask(img, pal["down"]))[1]   # y up
    right = Part(0.4, 0.4, 0.4, 0.6, 0, 0, origin="up")
    left = Part(0.4, 0.4, 0.4, -0.6, 0, 0, origin="down")
    img = render_image([right, left], legend=False, size=200)
    assert centroid(colour_mask(img, pal["up"]))[0] > centroid(colour_mask(img, pal["down"]))[0]   # x right
    # +z is toward the viewer: a front plate hides most of a plate behind it
    back = Part(1, 1, 0.1, 0, 0, -0.5, origin="down")
    front = Part(1, 1, 0.1, 0, 0, 0.5, origin="up")
    img = render_image([back, front], legend=False, size=200)
    assert colour_mask(img, pal["up"]).sum() > 3 * colour_mask(img, pal["down"]).sum()
    img = render_image([front, back], legend=False, size=200)                 # order does not matter
    assert colour_mask(img, pal["up"]).sum() > 3 * colour_mask(img, pal["down"]).sum()


def test_top_is_brightest_face():
    img = np.asarray(render_image([Part(1, 1, 1, 0, 0, 0, origin="f")], legend=False, size=200)).astype(float)
    lum = img.sum(axis=2)
    cube = lum < 700
    ys, xs = np.nonzero(cube)
    top = lum[ys.min() + 10, int(xs.mean())]
    low = lum[ys.max() - 20, int(xs.mean()) - 15]
    assert top > low


def test_comparison_panels(chair_parts):
    same = render_image(chair_parts, compare=chair_parts, size=256)
    a = np.asarray(same)
    top = 26                                                   # title bar
    left, right = a[top:top + 256, :256], a[top:top + 256, 256 + 8:256 + 8 + 256]
    assert np.array_equal(left, right)
    p = chair_parts[5]
    other = chair_parts[:5] + [Part(p.width, p.height * 1.5, p.depth, p.x_pos, p.y_pos + 0.1, p.z_pos,
                                    name=p.name, origin=p.origin)]
    b = np.asarray(render_image(chair_parts, compare=other, size=256))
    l2, r2 = b[top:top + 256, :256], b[top:top + 256, 256 + 8:256 + 8 + 256]
    assert not np.array_equal(l2, r2)
    assert np.array_equal(l2[200:], r2[200:])                   # the legs: same scale in both panels
    big = [Part(p.width * 2, p.height * 2, p.depth * 2, p.x_pos * 2, p.y_pos * 2, p.z_pos * 2) for p in chair_parts]
    c = np.asarray(render_image(chair_parts, compare=big, size=256))
    small, large = c[top:top + 256, :256], c[top:top + 256, 264:520]
    assert ink(Image.fromarray(small)).sum() * 3 < ink(Image.fromarray(large)).sum()


def test_palette_by_function_and_label(chair_parts):
    by_f = palette_for(p.origin for p in chair_parts)
    img = render_image(chair_parts + [Part(0.1, 0.1, 0.1, 0, 0.9, 0)], legend=False, size=256)
    assert shaded_mask(img, by_f["four_leg_base"]).sum() > 100
    assert shaded_mask(img, GREY).sum() > 10                     # the bare make_part
    by_l = palette_for(p.name for p in chair_parts)
    img = render_image(chair_parts, by="label", legend=False, size=256)
    assert shaded_mask(img, by_l["back_surface"]).sum() > 100
    assert shaded_mask(img, by_l["leg"]).sum() > 100
    assert len(set(palette_for(["a", "b", "c", "d", "e"]).values())) == 6   # distinct, plus grey


def test_legend_and_titles(chair_parts):
    plain = render_image(chair_parts, legend=False, size=200)
    with_legend = render_image(chair_parts, size=200)
    assert plain.size == (200, 200) and with_legend.height > 200
    titled = render_image(chair_parts, titles=["mine"], size=200)
    assert titled.height > with_legend.height
    with pytest.raises(GeometryError, match="titles"):
        render_image(chair_parts, titles=["a", "b"])


def test_render_errors(chair_parts, tmp_path):
    with pytest.raises(EmptyShapeError):
        render_image([])
    with pytest.raises(EmptyShapeError, match="prediction"):
        render_image(chair_parts, compare=[])
    with pytest.raises(GeometryError):
        render_image(chair_parts, by="colour")
    with pytest.raises(GeometryError, match="PNG"):
        render(chair_parts, tmp_path / "x.jpg")


def test_seed_sheet(tmp_path):
    path = render_seed_dir(EXAMPLES / "chair", tmp_path / "chair.png", columns=5, cell=128)
    img = Image.open(path)
    n = len(list((EXAMPLES / "chair" / "shapes").glob("*.json")))
    assert img.width == 5 * 128 and img.height >= -(-n // 5) * 128
    assert ink(img).mean() > 0.05
    with pytest.raises(GeometryInputError):
        render_seed_dir(tmp_path, tmp_path / "none.png")


def test_seed_dir_command_honours_size_title_and_limit(cli, tmp_path):
    from shapedsl.geometry.render import SHEET_LIMIT, TITLE_H
    from shapedsl.geometry.commands import render_command
    assert next(p for p in render_command.params if p.name == "limit").default == SHEET_LIMIT
    n = len(list((EXAMPLES / "lamp" / "shapes").glob("*.json")))
    assert n > 3
    r = cli("render", EXAMPLES / "lamp", "-o", tmp_path / "s.png", "--size", "96", "--limit", "3",
            "--title", "lamps")
    assert r.exit_code == 0, r.output
    assert "(3 shapes)" in r.output
    img = Image.open(tmp_path / "s.png")
    assert img.width == 3 * 96 and img.height > TITLE_H + 96
    assert ink(img)[:TITLE_H].mean() > 0.005                           # the title is drawn
    r = cli("render", EXAMPLES / "lamp", "-o", tmp_path / "all.png", "--size", "64", "--limit", "0")
    assert r.exit_code == 0 and f"({n} shapes)" in r.output
    img = Image.open(tmp_path / "all.png")
    assert img.width == 5 * 64 and img.height >= -(-n // 5) * 64
    r = cli("render", EXAMPLES / "lamp", "-o", tmp_path / "titled.png", "--size", "64", "--limit", "0",
            "--title", "lamps")
    assert Image.open(tmp_path / "titled.png").height == img.height + TITLE_H
    r = cli("render", EXAMPLES / "lamp", "-o", tmp_path / "x.png", "--title", "a", "--title", "b")
    assert r.exit_code == 2 and "one --title" in r.output


def test_seed_sheet_progress_and_limit_note(tmp_path):
    calls = []
    path = render_seed_dir(EXAMPLES / "lamp", tmp_path / "p.png", cell=64, limit=2, progress=calls.append)
    assert calls == [1] * 4
    img = Image.open(path)
    assert img.width == 2 * 64 and ink(img)[:20].any()                 # "first 2 of N shapes"
