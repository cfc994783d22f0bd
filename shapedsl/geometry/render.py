"""PNG renders of shapes with PIL: no GL, no display, no GPU.

:func:`render_image` draws opaque, Lambert-shaded, outlined cuboids from a fixed three-quarter
view (front, right side and top visible; y up, +z toward the viewer; see
:mod:`shapedsl.geometry.raster`), coloured per producing function (``by="function"``; grey
for bare ``make_part`` parts) or per label (``by="label"``), with the palette that mesh export
uses.  With ``compare=`` it draws two panels side by side (target, prediction) with one scale
and centre for both, titles over them, and one legend for both.  Images are rendered at
``SUPERSAMPLE`` times the size and reduced, which anti-aliases edges.

:func:`render_seed_dir` draws the ``shapes/*.json`` of a seed directory in a grid (the first
:data:`SHEET_LIMIT` unless told otherwise), coloured by label, for a person to look over.
"""
from __future__ import annotations

import io
import math
import os
from pathlib import Path
from typing import Any, Callable, Optional, Sequence

import numpy as np

from shapedsl.atomic import write_atomic
from shapedsl.geometry._common import GeometryError, GeometryInputError, part_boxes, require
from shapedsl.geometry.palette import BY_CHOICES, GREY, RGB, colour_key, palette_for
from shapedsl.geometry.raster import View, fit_view, rasterise, shade
from shapedsl.values import Part

SUPERSAMPLE = 2
TITLE_H = 26
PAD = 8


def _font(size: int) -> Any:
    ImageFont = require("PIL.ImageFont", "rendering")
    try:
        return ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1 has one bitmap size
        return ImageFont.load_default()


def _panel(parts: Sequence[Part], boxes: np.ndarray, view: View, by: str,
           palette: dict[Optional[str], RGB]) -> Any:
    Image = require("PIL.Image", "rendering")
    big = view.scaled(SUPERSAMPLE)
    _, owner, face = rasterise(boxes, big)
    colours = np.array([palette.get(colour_key(p, by), GREY) for p in parts], dtype=np.float64)
    pixels = shade(owner, face, colours)
    img = Image.fromarray(pixels, "RGB")
    return img.resize((view.width, view.height), Image.Resampling.BOX) if SUPERSAMPLE > 1 else img


def _legend_entries(keys: set[Optional[str]], by: str) -> list[tuple[str, RGB]]:
    palette = palette_for(keys)
    entries = [(k, palette[k]) for k in sorted(k for k in keys if k is not None)]
    if None in keys:
        entries.append(("make_part" if by == "function" else "(unlabelled)", GREY))
    return entries


def _legend(draw: Any, entries: list[tuple[str, RGB]], x0: int, y0: int, width: int, font: Any,
            dry: bool = False) -> int:
    """Lay out (and unless ``dry``, draw) legend swatches from ``(x0, y0)``; returns the height."""
    x, y, line_h = x0, y0, 18
    for name, rgb in entries:
        w = 14 + 5 + int(math.ceil(draw.textlength(name, font=font))) + 14
        if x > x0 and x + w > x0 + width:
            x, y = x0, y + line_h
        if not dry:
            draw.rectangle([x, y + 2, x + 12, y + 14], fill=rgb, outline=(40, 40, 40))
            draw.text((x + 18, y + 1), name, fill=(0, 0, 0), font=font)
        x += w
    return y - y0 + line_h


def _check_by(by: str) -> None:
    if by not in BY_CHOICES:
        raise GeometryError(f"colour by must be one of {', '.join(BY_CHOICES)}, got {by!r}")


def render_image(parts: Sequence[Part], by: str = "function", compare: Optional[Sequence[Part]] = None,
                 titles: Optional[Sequence[str]] = None, size: int = 512, legend: bool = True) -> Any:
    """A ``PIL.Image`` of the shape (one ``size`` x ``size`` panel), or of the shape and
    ``compare`` side by side (titles default to ``("target", "prediction")``)."""
    Image = require("PIL.Image", "rendering")
    ImageDraw = require("PIL.ImageDraw", "rendering")
    _check_by(by)
    if not isinstance(size, int) or not 32 <= size <= 4096:
        raise GeometryError(f"render size must be an integer in [32, 4096], got {size!r}")
    shapes = [list(parts)] + ([list(compare)] if compare is not None else [])
    boxes = [part_boxes(s, "target" if compare is not None and k == 0 else
                        "prediction" if k else "shape") for k, s in enumerate(shapes)]
    if titles is None and compare is not None:
        titles = ("target", "prediction")
    titles = list(titles or [])
    if titles and len(titles) != len(shapes):
        raise GeometryError(f"{len(titles)} titles for {len(shapes)} panels")
    keys = {colour_key(p, by) for s in shapes for p in s}
    palette = palette_for(keys)
    view = fit_view(boxes, size, size)
    panels = [_panel(s, b, view, by, palette) for s, b in zip(shapes, boxes)]
    font = _font(14)
    entries = _legend_entries(keys, by) if legend else []
    total_w = size * len(panels) + PAD * (len(panels) - 1)
    probe = ImageDraw.Draw(Image.new("RGB", (1, 1)))
    legend_h = _legend(probe, entries, PAD, 0, total_w - 2 * PAD, font, dry=True) + PAD if entries else 0
    top = TITLE_H if titles else 0
    out = Image.new("RGB", (total_w, top + size + legend_h), (255, 255, 255))
    draw = ImageDraw.Draw(out)
    for k, panel in enumerate(panels):
        x = k * (size + PAD)
        out.paste(panel, (x, top))
        if titles:
            tw = draw.textlength(titles[k], font=_font(16))
            draw.text((x + (size - tw) / 2, 4), titles[k], fill=(0, 0, 0), font=_font(16))
        if k:
            draw.line([(x - PAD // 2, top), (x - PAD // 2, top + size)], fill=(210, 210, 210), width=1)
    if entries:
        _legend(draw, entries, PAD, top + size + 2, total_w - 2 * PAD, font)
    return out


def save_png(image: Any, path: str | os.PathLike) -> Path:
    """Write a PIL image as PNG, atomically."""
    path = Path(path)
    if path.suffix.lower() != ".png":
        raise GeometryError(f"{path}: renders are PNG files (use a .png name)")
    buf = io.BytesIO()
    image.save(buf, format="PNG", optimize=True)
    return write_atomic(path, buf.getvalue(), error=GeometryError)


def render(parts: Sequence[Part], path: str | os.PathLike, by: str = "function",
           compare: Optional[Sequence[Part]] = None, titles: Optional[Sequence[str]] = None,
           size: int = 512, legend: bool = True) -> Path:
    """:func:`render_image` written to ``path`` (PNG)."""
    return save_png(render_image(parts, by=by, compare=compare, titles=titles, size=size, legend=legend), path)


#: How many shapes a seed-directory sheet draws unless told otherwise.
SHEET_LIMIT = 100


def seed_shape_files(directory: str | os.PathLike) -> list[Path]:
    """A seed directory's ``shapes/*.json``, sorted by file name (GeometryInputError if none)."""
    folder = Path(directory)
    files = sorted((folder / "shapes").glob("*.json")) if (folder / "shapes").is_dir() else []
    if not files:
        raise GeometryInputError(f"{folder}: no shapes/*.json files (is it a seed directory?)")
    return files


def render_seed_dir(directory: str | os.PathLike, out_png: str | os.PathLike, columns: int = 5,
                    cell: int = 256, by: str = "label", title: Optional[str] = None,
                    limit: Optional[int] = SHEET_LIMIT,
                    progress: Optional[Callable[[int], None]] = None) -> Path:
    """A grid of the ``shapes/*.json`` shapes of a seed directory (sorted by file name; the
    first ``limit``, None for all), one scale for all cells of ``cell`` pixels, coloured by
    label, titled with id and part count, one legend; ``title`` over the sheet (it says "first
    N of M" when ``limit`` cut the list).  ``progress(k)`` is called after each shape is loaded
    and after each is drawn (2 x N calls in all)."""
    from shapedsl.geometry.io import load_shape
    Image = require("PIL.Image", "rendering")
    ImageDraw = require("PIL.ImageDraw", "rendering")
    _check_by(by)
    if not isinstance(cell, int) or not 32 <= cell <= 4096:
        raise GeometryError(f"sheet cell size must be an integer in [32, 4096], got {cell!r}")
    if limit is not None and limit < 1:
        raise GeometryError(f"limit must be >= 1, got {limit!r}")
    every = seed_shape_files(directory)
    files = every if limit is None else every[:limit]
    shapes = []
    for f in files:
        shapes.append(load_shape(f))
        if progress:
            progress(1)
    boxes = [part_boxes(s.parts, s.source) for s in shapes]
    keys = {colour_key(p, by) for s in shapes for p in s.parts}
    palette = palette_for(keys)
    view = fit_view(boxes, cell, cell - 18)
    columns = max(1, min(columns, len(shapes)))
    rows = math.ceil(len(shapes) / columns)
    font = _font(13)
    width = columns * cell
    probe = ImageDraw.Draw(Image.new("RGB", (1, 1)))
    entries = _legend_entries(keys, by)
    legend_h = _legend(probe, entries, PAD, 0, width - 2 * PAD, font, dry=True) + PAD
    if len(files) < len(every):
        title = f"{title + ': ' if title else ''}first {len(files)} of {len(every)} shapes"
    top = TITLE_H if title else 0
    sheet = Image.new("RGB", (width, top + rows * cell + legend_h), (255, 255, 255))
    draw = ImageDraw.Draw(sheet)
    if title:
        big = _font(16)
        draw.text((max(PAD, (width - draw.textlength(title, font=big)) / 2), 4), title, fill=(0, 0, 0), font=big)
    for n, (shape, b) in enumerate(zip(shapes, boxes)):
        x, y = (n % columns) * cell, top + (n // columns) * cell
        sheet.paste(_panel(shape.parts, b, view, by, palette), (x, y + 18))
        draw.text((x + 5, y + 3), f"{shape.id or files[n].stem}  ({len(shape.parts)} parts)",
                  fill=(0, 0, 0), font=font)
        draw.rectangle([x, y, x + cell - 1, y + cell - 1], outline=(205, 205, 205))
        if progress:
            progress(1)
    _legend(draw, entries, PAD, top + rows * cell + 4, width - 2 * PAD, font)
    return save_png(sheet, out_png)
