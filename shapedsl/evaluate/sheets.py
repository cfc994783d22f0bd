"""Contact sheets: for each system and metric, the worst and the best shapes, each row the input
shape (coloured by its PartNet labels) beside the inferred program (coloured by the function
that made each part; bare ``make_part`` parts grey), one PNG per (system, metric)."""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from shapedsl.evaluate.records import pred_parts
from shapedsl.values import Part

if TYPE_CHECKING:  # pragma: no cover
    from shapedsl.evaluate.records import EvalRun

#: metric -> True when higher is better.
SHEET_METRICS = {"f1": True, "fscore": True, "voxel_iou": True, "chamfer": False}
CELL = 240


def _label_coloured(parts) -> list[Part]:
    """The input's parts keyed by label in the function palette, so one legend names both."""
    return [Part(*p.as_tuple(), name=p.name, origin=p.name) for p in parts]


def _row_image(shape, row: dict, metric: str, tag: str):
    from shapedsl.geometry.render import render_image
    pred = pred_parts(row)
    value = row.get(metric)
    title = f"{tag} {metric} {value:.3g}" if isinstance(value, (int, float)) else f"{tag} {metric} n/a"
    titles = (f"{shape.id}: input (labels)", f"{row['system']}: {title}")
    if not pred:
        return render_image(_label_coloured(shape.parts), by="function", titles=(titles[0],), size=CELL)
    return render_image(_label_coloured(shape.parts), by="function", compare=pred, titles=titles, size=CELL)


def write_sheets(run: "EvalRun", folder: Path) -> list[str]:
    """Write the sheets; returns their paths (or one note when rendering is not installed)."""
    try:
        from PIL import Image, ImageDraw
        from shapedsl.geometry.render import save_png
    except ImportError as exc:
        return [f"no contact sheets: {exc} (pip install 'shapedsl[geometry]')"]
    shapes = {s.id: s for s in run.shapes}
    folder.mkdir(parents=True, exist_ok=True)
    k = max(1, run.config.sheet_rows)
    written = []
    for system in run.systems:
        rows = [r for r in run.rows if r["system"] == system]
        for metric, higher in SHEET_METRICS.items():
            scored = [r for r in rows if r.get(metric) is not None]
            if not scored:
                continue
            order = sorted(scored, key=lambda r: (r[metric] if higher else -r[metric], r["id"]))
            worst = order[:k]
            best = [r for r in reversed(order[-k:]) if r not in worst]
            images = [("worst", r, _row_image(shapes[r["id"]], r, metric, "worst")) for r in worst]
            images += [("best", r, _row_image(shapes[r["id"]], r, metric, "best")) for r in best]
            width = max(im.width for _, _, im in images)
            head = 30
            sheet = Image.new("RGB", (width, head + sum(im.height + 6 for _, _, im in images)), (255, 255, 255))
            draw = ImageDraw.Draw(sheet)
            draw.text((8, 8), f"{system}: the {len(worst)} worst and {len(best)} best shapes by {metric}",
                      fill=(0, 0, 0))
            y = head
            for _, _, im in images:
                sheet.paste(im, (0, y))
                y += im.height + 6
                draw.line([(0, y - 3), (width, y - 3)], fill=(180, 180, 180))
            path = folder / f"{system}_{metric}.png"
            save_png(sheet, path)
            written.append(str(path))
    return written


__all__ = ["SHEET_METRICS", "write_sheets"]
