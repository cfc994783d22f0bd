"""Seed shapes as the prompts show them: a labelled part list, and a render as a PNG data URL."""
from __future__ import annotations

import base64
import io
from pathlib import Path

from shapedsl.seeds.importers import Shape, read_shape
from shapedsl.values import Part


def _n(v: float) -> str:
    return f"{v:.3f}".rstrip("0").rstrip(".") if abs(v) >= 5e-4 else "0"


def part_list(shape: Shape) -> str:
    return "\n".join(f"{i}: {p.label}, centre ({', '.join(_n(c) for c in p.center)}), "
                     f"size ({', '.join(_n(s) for s in p.size)})" for i, p in enumerate(shape.parts))


def parts_of(shape: Shape) -> list[Part]:
    return [p.part() for p in shape.parts]


def data_url(shape: Shape, size: int = 256) -> str:
    """The shape rendered by label (no text in the picture: the part list carries the labels)."""
    from shapedsl.geometry.render import render_image
    image = render_image(parts_of(shape), by="label", size=size, legend=False)
    buf = io.BytesIO()
    image.save(buf, format="PNG", optimize=True)
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def load_shapes(folder: Path) -> dict[str, Shape]:
    return {p.stem: read_shape(p) for p in sorted(Path(folder).glob("*.json"))}
