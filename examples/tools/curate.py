"""Find, look at and write the seed shapes of examples/{chair,table,storage}/ from PartNet boxes.

    python examples/tools/curate.py list --category chair              # every shape, its patterns
    python examples/tools/curate.py list --category chair --pattern sled_base
    python examples/tools/curate.py sheet --category table --pattern pedestal -o /tmp/ped.png
    python examples/tools/curate.py sheet --ids chair_2248,chair_39009 -o /tmp/two.png
    python examples/tools/curate.py sheet --unlabelled --ids chair_37300 -o /tmp/u.png
    python examples/tools/curate.py write                              # CHOSEN -> examples/

Patterns are found from labels and box geometry (the detectors below); the contact sheet draws
each shape's boxes in an oblique view plus front and side views, coloured by label, so a person
can check the detectors and choose by looking.  ``write`` checks that every pattern of a
category appears in at least two chosen shapes, writes ``<category>/shapes/<id>.json``,
``<category>/selection.md`` and ``<category>/seeds.png``, and copies the data licence.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import math
import shutil
import sys
from collections import Counter
from dataclasses import replace
from pathlib import Path
from typing import Callable, Sequence

from PIL import Image, ImageDraw, ImageFont

from shapedsl.seeds.importers import (PARTNET_BOXES_LICENSE, SeedPart, Shape, bounds,
                                      load_partnet_boxes, write_shape)

ROOT = Path(__file__).resolve().parents[2]
DATA = (ROOT / ".." / "shared" / "data" / "partnet-boxes").resolve()
LABELLED, UNLABELLED = DATA / "labelled.json", DATA / "unlabelled.jsonl"
CATEGORIES = ("chair", "table", "storage")

# ------------------------------------------------------------------ pattern detectors


def _lab(parts: Sequence[SeedPart], *labels: str) -> list[SeedPart]:
    return [p for p in parts if p.label in labels]


def _back(parts: Sequence[SeedPart]) -> tuple[list[SeedPart], tuple, tuple]:
    back = _lab(parts, "back_surface", "back_frame", "back_connector")
    if not back:
        return [], (0, 0, 0), (0, 0, 0)
    lo, hi = bounds(back)
    return back, lo, hi


def rungs(parts: Sequence[SeedPart]) -> list[SeedPart]:
    """Horizontal back bars: at least 60% of the back's width and flat (height < width / 3)."""
    back, lo, hi = _back(parts)
    bw, bh = hi[0] - lo[0], hi[1] - lo[1]
    return [p for p in back if p.size[0] >= 0.6 * bw and p.size[1] < p.size[0] / 3
            and p.size[1] <= 0.3 * bh]


def slats(parts: Sequence[SeedPart]) -> list[SeedPart]:
    """Vertical back bars away from the back's two side edges (the side posts do not count)."""
    back, lo, hi = _back(parts)
    bw, bh = hi[0] - lo[0], hi[1] - lo[1]
    mid = (lo[0] + hi[0]) / 2
    return [p for p in back if p.size[1] >= 0.4 * bh and p.size[0] <= 0.2 * bw
            and p.size[1] > 2.5 * p.size[0] and abs(p.center[0] - mid) < 0.38 * bw]


def _panel_frame(parts: Sequence[SeedPart]) -> bool:
    back, lo, hi = _back(parts)
    panels = [p for p in _lab(parts, "back_surface")
              if p.size[0] >= 0.5 * (hi[0] - lo[0]) and p.size[1] >= 0.3 * (hi[1] - lo[1])]
    return bool(panels) and len(_lab(parts, "back_frame")) >= 2


def _central_column(parts: Sequence[SeedPart]) -> bool:
    """A narrow column under the middle of the seat (labelled central_support or a lone leg)."""
    lo, hi = bounds(parts)
    w = hi[0] - lo[0]
    cols = [p for p in _lab(parts, "central_support", "leg")
            if p.center[1] < 0 and p.size[0] < 0.3 * w and abs(p.center[0]) < 0.05 * w]
    return bool(cols) and len(_lab(parts, "leg")) <= 1


def _top_bottom(parts: Sequence[SeedPart]) -> float:
    return min((p.center[1] - p.size[1] / 2 for p in _lab(parts, "top_surface")), default=9.0)


def aprons(parts: Sequence[SeedPart]) -> list[SeedPart]:
    """Horizontal bars tucked right under the table top."""
    y = _top_bottom(parts)
    return [p for p in _lab(parts, "base_connector", "base_stretcher", "top_frame")
            if p.size[1] < max(p.size[0], p.size[2]) / 2
            and abs(p.center[1] + p.size[1] / 2 - y) < 0.06]


def _low_bars(parts: Sequence[SeedPart]) -> bool:
    """Three or more legs joined by bars in the lower part of the base (stretchers, runners)."""
    y = _top_bottom(parts)
    bars = [p for p in _lab(parts, "base_stretcher", "base_runner", "base_connector")
            if p.size[1] < max(p.size[0], p.size[2]) / 2 and p.center[1] < y - 0.15]
    return len(_lab(parts, "leg")) >= 3 and bool(bars)


def _trestle(parts: Sequence[SeedPart]) -> bool:
    legs = _lab(parts, "leg")
    return len(legs) == 2 and abs(legs[0].center[0] - legs[1].center[0]) > 0.5 and bool(
        _lab(parts, "base_runner", "base_connector", "base_stretcher"))


def shelves(parts: Sequence[SeedPart]) -> list[SeedPart]:
    """Flat boards in a table's base, at least 40% of the top's width and 25% of its depth."""
    tops = _lab(parts, "top_surface")
    if not tops:
        return []
    t = max(tops, key=lambda p: p.size[0] * p.size[2])
    return [p for p in _lab(parts, "base_stretcher", "base_connector", "shelf")
            if p.size[0] >= 0.4 * t.size[0] and p.size[2] >= 0.25 * t.size[2]
            and p.size[1] < 0.5 * min(p.size[0], p.size[2]) and p.center[1] < t.center[1] - 0.2]


def _carcass(parts: Sequence[SeedPart]) -> bool:
    """A box frame: separate side, top/bottom and back boards (not one block for the body)."""
    frame = _lab(parts, "frame_panel", "frame_bar")
    lo, hi = bounds(parts)
    sides = [p for p in frame if p.size[0] < 0.15 * (hi[0] - lo[0]) and p.size[1] > 0.5]
    flats = [p for p in frame if p.size[1] < 0.1 and p.size[0] > 0.5 * (hi[0] - lo[0])]
    return len(sides) >= 2 and len(flats) >= 2


Detector = Callable[[Sequence[SeedPart]], bool]
PATTERNS: dict[str, dict[str, tuple[str, Detector]]] = {
    "chair": {
        "four_leg_base": ("four legs (no runners)",
                          lambda ps: len(_lab(ps, "leg")) == 4 and not _lab(ps, "runner")),
        "sled_base": ("legs stand on runners (sled)", lambda ps: bool(_lab(ps, "runner"))),
        "pedestal_base": ("one central column on a foot/star base", _central_column),
        "ladder_back": ("two or more horizontal back rungs/rails", lambda ps: len(rungs(ps)) >= 2),
        "slatted_back": ("two or more vertical slats/spindles inside the back",
                         lambda ps: len(slats(ps)) >= 2),
        "panel_back_frame": ("a back panel held by back_frame posts/rails", _panel_frame),
        "armrests": ("arms", lambda ps: bool(_lab(ps, "arm"))),
        "leg_stretchers": ("bars between the legs (bar_stretcher)",
                           lambda ps: bool(_lab(ps, "bar_stretcher"))),
    },
    "table": {
        "four_leg_aprons": ("four legs with aprons under the top",
                            lambda ps: len(_lab(ps, "leg")) == 4 and len(aprons(ps)) >= 2),
        "trestle": ("two end supports joined by runners/stretchers", _trestle),
        "pedestal": ("a central pedestal", lambda ps: bool(_lab(ps, "pedestal"))),
        "side_frame": ("a frame around the top (top_frame)",
                       lambda ps: bool(_lab(ps, "top_frame"))),
        "shelf_base": ("a flat board low in the base", lambda ps: bool(shelves(ps))),
        "leg_stretchers": ("legs joined low down by stretchers or foot runners", _low_bars),
    },
    "storage": {
        "drawers": ("drawer fronts", lambda ps: bool(_lab(ps, "drawer_box"))),
        "doors": ("doors", lambda ps: bool(_lab(ps, "door"))),
        "shelves": ("shelves", lambda ps: bool(_lab(ps, "shelf"))),
        "box_frame": ("a carcass of separate side, top/bottom and back boards", _carcass),
        "plinth": ("a plinth of base panels under the body",
                   lambda ps: bool(_lab(ps, "base_panel"))),
    },
}


def patterns_of(shape: Shape) -> list[str]:
    return [k for k, (_, f) in PATTERNS[shape.category].items() if f(shape.parts)]


# ------------------------------------------------------------------ the chosen seeds

#: Labelled shapes chosen for each category (ids of labelled.json), one per PartNet group where
#: the data allows it; see NOTES for where it does not.
CHOSEN: dict[str, list[str]] = {
    "chair": [
        "chair_2248", "chair_39926",                # sled (group_80 is the only one with runners)
        "chair_2759", "chair_35071",                # ladder backs
        "chair_2503", "chair_36881", "chair_3280",  # spindle backs (3280 also has rails)
        "chair_40809", "chair_41088", "chair_37582", "chair_42171",  # panel backs with frames
        "chair_35596", "chair_45063",               # armrests
        "chair_42541", "chair_2645", "chair_555", "chair_3078", "chair_182",  # four-leg variety
    ],
    "table": [
        "table_19027", "table_22735",               # pedestals
        "table_19808", "table_27571",               # top_frame (only in group_35)
        "table_21868", "table_30690",               # shelf boards (30690 is also a trestle)
        "table_24666", "table_26206", "table_25736",  # trestles
        "table_25540", "table_19127", "table_22826", "table_21207",  # legs with aprons
        "table_21659", "table_19728", "table_19268", "table_21437", "table_18844",
        "table_21543", "table_27326",               # other four/six-leg bases
    ],
    "storage": [
        "storage_45237", "storage_46401",           # drawer + door (drawers only in group_72)
        "storage_45198", "storage_45524",           # door, shelves, carcass, plinth
        "storage_39286", "storage_45390", "storage_46155",  # door on a plinth box
        "storage_46420", "storage_46884", "storage_47294",  # doors and a shelf, no plinth
        "storage_48851", "storage_48948", "storage_48078", "storage_49196", "storage_45806",
        "storage_45132", "storage_48242", "storage_47296", "storage_45909", "storage_45478",
    ],
}

#: Unlabelled shapes used where labelled.json has no example of a pattern: labels given here by
#: hand, one per part in file order, after looking at the shape on a contact sheet.  No labelled
#: chair has a pedestal or swivel base.
HAND_LABELLED: dict[str, list[str]] = {
    "chair_42725": ["seat_surface", "back_surface", "pedestal", "central_support"],
    "chair_39646": ["seat_surface", "pedestal", "central_support", "back_surface",
                    "back_connector", "arm", "arm", "arm", "arm"],
}


def groups_of() -> dict[str, list[str]]:
    return {r["id"]: r["groups"] for r in json.loads(LABELLED.read_text())}


def load(ids: Sequence[str] | None = None, category: str | None = None,
         unlabelled: bool = False) -> list[Shape]:
    shapes = load_partnet_boxes(UNLABELLED if unlabelled else LABELLED, ids=ids, category=category)
    out = []
    for s in shapes:
        if s.id in HAND_LABELLED:
            labels = HAND_LABELLED[s.id]
            assert len(labels) == len(s.parts), s.id
            s = replace(s, parts=tuple(replace(p, label=lab) for p, lab in zip(s.parts, labels)),
                        description=s.description + "; labels given by hand from geometry "
                        "(PartNet's labels for this shape are not in the data)")
        out.append(s)
    return out


# ------------------------------------------------------------------ contact sheets

PALETTE = {
    "leg": (150, 75, 40), "foot": (120, 60, 30), "runner": (230, 120, 20),
    "pedestal": (200, 40, 40), "central_support": (120, 170, 110),
    "seat_surface": (40, 90, 220), "seat_support": (100, 140, 240), "seat_frame": (20, 50, 150),
    "back_surface": (235, 110, 130), "back_frame": (170, 30, 80), "back_connector": (250, 180, 60),
    "arm": (40, 170, 80), "bar_stretcher": (140, 100, 200), "top_surface": (60, 130, 200),
    "top_frame": (20, 60, 130), "base_connector": (240, 170, 40), "base_stretcher": (140, 90, 200),
    "base_runner": (230, 110, 20), "base_drawer": (60, 170, 160), "frame_panel": (170, 170, 185),
    "frame_bar": (90, 90, 110), "shelf": (60, 160, 90), "base_panel": (150, 80, 40),
    "door": (60, 120, 210), "drawer_box": (220, 70, 60), "foot_base": (120, 60, 30),
}


def colour(label: str | None) -> tuple[int, int, int]:
    if label in PALETTE:
        return PALETTE[label]
    h = hashlib.md5(str(label).encode()).digest()
    return (60 + h[0] % 160, 60 + h[1] % 160, 60 + h[2] % 160)


def _project(p: Sequence[float], yaw: float = -32, pitch: float = 22) -> tuple[float, float, float]:
    """Oblique view from the front right, above: screen (u, v) and depth (larger is nearer)."""
    a, b = math.radians(yaw), math.radians(pitch)
    x1 = p[0] * math.cos(a) + p[2] * math.sin(a)
    z1 = -p[0] * math.sin(a) + p[2] * math.cos(a)
    return x1, -(p[1] * math.cos(b) - z1 * math.sin(b)), z1 * math.cos(b) + p[1] * math.sin(b)


# Corner i of a box has x, y, z offsets from bits 2, 1, 0 of i.
FACES = [((0, 1, 3, 2), (-1, 0, 0)), ((4, 5, 7, 6), (1, 0, 0)), ((0, 1, 5, 4), (0, -1, 0)),
         ((2, 3, 7, 6), (0, 1, 0)), ((0, 2, 6, 4), (0, 0, -1)), ((1, 3, 7, 5), (0, 0, 1))]


def draw_oblique(parts: Sequence[SeedPart], size: int) -> Image.Image:
    img = Image.new("RGBA", (size, size), (255, 255, 255, 255))
    s, o = size * 0.42, size / 2

    def order(p: SeedPart) -> float:
        return _project(p.center)[2]

    for p in sorted(parts, key=order):
        corners = [[p.center[k] + (0.5 if (i >> (2 - k)) & 1 else -0.5) * p.size[k]
                    for k in range(3)] for i in range(8)]
        pts = [_project(c) for c in corners]
        layer = Image.new("RGBA", img.size, (0, 0, 0, 0))
        d = ImageDraw.Draw(layer)
        base = colour(p.label)
        for idx, n in FACES:
            if _project(n)[2] <= 0:
                continue
            shade = 1.15 if n[1] == 1 else (0.95 if n[2] == 1 else 0.8)
            fill = tuple(min(255, int(c * shade)) for c in base) + (190,)
            d.polygon([(o + pts[i][0] * s, o + pts[i][1] * s) for i in idx], fill=fill,
                      outline=(30, 30, 30, 255))
        img = Image.alpha_composite(img, layer)
    return img


def draw_ortho(parts: Sequence[SeedPart], size: int, axis: int) -> Image.Image:
    """Front view (axis 2: looking along -z) or side view (axis 0: from +x, front to the right)."""
    img = Image.new("RGB", (size, size), (248, 248, 248))
    d = ImageDraw.Draw(img)
    s, o = size * 0.45, size / 2
    u = 0 if axis == 2 else 2
    for p in sorted(parts, key=lambda q: q.center[axis]):
        x0, x1 = p.center[u] - p.size[u] / 2, p.center[u] + p.size[u] / 2
        y0, y1 = p.center[1] - p.size[1] / 2, p.center[1] + p.size[1] / 2
        d.rectangle([o + x0 * s, o - y1 * s, o + x1 * s, o - y0 * s], fill=colour(p.label),
                    outline=(30, 30, 30))
    return img


def contact_sheet(shapes: Sequence[Shape], path: Path, columns: int = 5, cell: int = 230,
                  notes: dict[str, str] | None = None) -> None:
    """One cell per shape: oblique view, front and side views, id, groups and patterns."""
    font = ImageFont.load_default(size=11)
    groups = groups_of()
    rows = max(1, math.ceil(len(shapes) / columns))
    ch = cell + cell // 2 + 34
    sheet = Image.new("RGB", (columns * cell, rows * ch), (255, 255, 255))
    for n, shape in enumerate(shapes):
        x, y = (n % columns) * cell, (n // columns) * ch
        sheet.paste(draw_oblique(shape.parts, cell).convert("RGB"), (x, y))
        sheet.paste(draw_ortho(shape.parts, cell // 2, 2), (x, y + cell))
        sheet.paste(draw_ortho(shape.parts, cell // 2, 0), (x + cell // 2, y + cell))
        d = ImageDraw.Draw(sheet)
        g = ",".join(s.split("_")[1] for s in groups.get(shape.id, [])) or "-"
        d.text((x + 4, y + 2), f"{shape.id}  g{g}  {len(shape.parts)}p", fill=(0, 0, 0), font=font)
        text = (notes or {}).get(shape.id) or " ".join(patterns_of(shape))
        words, lines = text.split(), [""]
        for w in words:
            if len(lines[-1]) + len(w) > 38:
                lines.append("")
            lines[-1] += w + " "
        for k, line in enumerate(lines[:2]):
            d.text((x + 4, y + cell + cell // 2 + 3 + 14 * k), line, fill=(0, 0, 0), font=font)
        d.rectangle([x, y, x + cell - 1, y + ch - 1], outline=(200, 200, 200))
    legend = sorted({p.label for s in shapes for p in s.parts if p.label}, key=str)
    sheet = _with_legend(sheet, legend, font)
    sheet.quantize(colors=128, method=Image.Quantize.MEDIANCUT).save(path, optimize=True)


def _with_legend(sheet: Image.Image, labels: Sequence[str], font) -> Image.Image:
    out = Image.new("RGB", (sheet.width, sheet.height + 22), (255, 255, 255))
    out.paste(sheet, (0, 22))
    d, x = ImageDraw.Draw(out), 4
    for lab in labels:
        d.rectangle([x, 5, x + 12, 17], fill=colour(lab), outline=(30, 30, 30))
        d.text((x + 16, 5), lab, fill=(0, 0, 0), font=font)
        x += 22 + int(d.textlength(lab, font=font))
    return out


# ------------------------------------------------------------------ commands


def cmd_list(args: argparse.Namespace) -> None:
    groups = groups_of()
    for s in load(category=args.category, unlabelled=args.unlabelled):
        pats = patterns_of(s)
        if args.pattern and args.pattern not in pats:
            continue
        labels = Counter(p.label for p in s.parts)
        print(f"{s.id:14s} {','.join(groups.get(s.id, [])) or '-':60s} {' '.join(pats)}")
        if args.verbose:
            print("    ", dict(labels))


def cmd_sheet(args: argparse.Namespace) -> None:
    if args.ids:
        shapes = load(ids=args.ids.split(","), unlabelled=args.unlabelled)
    else:
        shapes = [s for s in load(category=args.category, unlabelled=args.unlabelled)
                  if not args.pattern or args.pattern in patterns_of(s)]
    shapes = shapes[:args.limit]
    contact_sheet(shapes, Path(args.output), columns=args.columns)
    print(f"{len(shapes)} shapes -> {args.output}")


def cmd_write(args: argparse.Namespace) -> None:
    out = Path(args.out)
    groups = groups_of()
    shutil.copyfile(DATA / "LICENSE-source", out / "LICENSE-data")
    for cat in args.categories:
        hand = [i for i in HAND_LABELLED if i.startswith(cat + "_")]
        shapes = load(ids=CHOSEN[cat]) + (load(ids=hand, unlabelled=True) if hand else [])
        count = Counter(p for s in shapes for p in patterns_of(s))
        missing = [p for p in PATTERNS[cat] if count[p] < 2]
        if missing:
            sys.exit(f"{cat}: patterns in fewer than 2 shapes: {missing}")
        folder = out / cat
        keep = {s.id for s in shapes}
        for old in (folder / "shapes").glob("*.json"):  # drop seeds an earlier run wrote
            if old.stem not in keep and PARTNET_BOXES_LICENSE in old.read_text():
                old.unlink()
        for s in shapes:
            pats = ", ".join(p.replace("_", " ") for p in patterns_of(s))
            write_shape(replace(s, description=f"{s.description}. Shows: {pats}."),
                        folder / "shapes" / f"{s.id}.json")
        contact_sheet(shapes, folder / "seeds.png")
        (folder / "selection.md").write_text(selection_md(cat, shapes, groups, count))
        print(f"{cat}: {len(shapes)} shapes, patterns {dict(count)}")


def selection_md(cat: str, shapes: Sequence[Shape], groups: dict[str, list[str]],
                 count: Counter) -> str:
    lines = [f"# {cat.capitalize()} seed shapes", "",
             f"{len(shapes)} shapes from PartNet (`partnet-boxes`, licence: `../LICENSE-data`), "
             "chosen with `examples/tools/curate.py` and checked by eye on `seeds.png`. The "
             "patterns below are what curate.py's detectors find in each shape (labels and box "
             "geometry), so the table can be re-checked with `curate.py list`.", "",
             "| pattern | meaning | shapes |", "| --- | --- | --- |"]
    for p, (meaning, _) in PATTERNS[cat].items():
        lines.append(f"| `{p}` | {meaning} | {count[p]} |")
    lines += ["", "| id | parts | PartNet groups | patterns |", "| --- | --- | --- | --- |"]
    for s in shapes:
        g = ", ".join(groups.get(s.id, [])) or "none (unlabelled set; labels given by hand)"
        lines.append(f"| `{s.id}` | {len(s.parts)} | {g} | {', '.join(patterns_of(s))} |")
    used = Counter(x for s in shapes for x in groups.get(s.id, []))
    lines += ["", "## Groups", "",
              "PartNet groups are families of near-duplicates. Shapes in a group used here must "
              "stay out of any evaluation set built from these categories. Groups used (how many "
              "chosen shapes are in each):", ""]
    lines += [f"- `{g}`: {n}" for g, n in sorted(used.items())]
    return "\n".join(lines + [""]) + NOTES.get(cat, "")


NOTES: dict[str, str] = {
    "chair": """
## Notes on the data

- No chair in `labelled.json` has a pedestal or swivel base: every labelled chair stands on four
  legs or four feet. `chair_42725` and `chair_39646` are real PartNet shapes from
  `unlabelled.jsonl`, labelled by hand in `curate.py` (`HAND_LABELLED`: `pedestal` is the foot
  plate, `central_support` the column, as in PartNet's names); the unlabelled set has no
  `groups`, so they cannot be checked for near-duplicates.
- Runners exist only in `group_80` (5 shapes), so both sled chairs come from it. The 19 chair
  groups cannot give 20 shapes without a repeat anyway; `group_29` and `group_82` (which holds
  near-copies of `group_31`) are left unused for evaluation.
- Back tilts were dropped in the data, so reclined backs stand upright.
""",
    "table": """
## Notes on the data

- `top_frame` occurs only in `group_35` (5 shapes), so both `side_frame` shapes come from it.
- Shelf boards are rare in the labelled tables: `table_21868` (a `base_stretcher` board between
  the lower stretchers) and `table_30690` (a `base_connector` board on a trestle base).
- The `group_92` tables have no `top_surface`: their top is labelled `base_connector`. None is
  used. `group_39` and `group_85` are left unused for evaluation.
""",
    "storage": """
## Notes on the data

- `labelled.json` has 53 storage shapes in only 9 groups, so 20 shapes must share groups: two
  to four chosen shapes touch each group (groups 21 and 49 go together on most bookcases, as do
  20 and 45 on the plinth blocks), picking the members that differ most. No labelled storage group is left for evaluation; use
  `unlabelled.jsonl` (which has no group information) for that.
- `drawer_box` occurs only in `group_72` (5 near-identical cabinets), hence two of them.
- No labelled storage shape has legs, and no part is labelled `foot_base` (the data README lists
  it): the legs/plinth pattern is met by `base_panel` plinths only.
- Several bodies are one `frame_panel` block (groups 20, 23, 45); `storage_48464` (not used) has
  `shelf` parts that stand upright at the front.
""",
}


def main(argv: Sequence[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    for name in ("list", "sheet"):
        p = sub.add_parser(name)
        p.add_argument("--category", choices=CATEGORIES)
        p.add_argument("--pattern")
        p.add_argument("--unlabelled", action="store_true", help="read unlabelled.jsonl")
        if name == "list":
            p.add_argument("-v", "--verbose", action="store_true")
        else:
            p.add_argument("--ids", help="comma-separated ids")
            p.add_argument("-o", "--output", default="contact.png")
            p.add_argument("--columns", type=int, default=6)
            p.add_argument("--limit", type=int, default=60)
    w = sub.add_parser("write")
    w.add_argument("--out", default=str(ROOT / "examples"))
    w.add_argument("--categories", nargs="*", default=list(CATEGORIES))
    args = ap.parse_args(argv)
    {"list": cmd_list, "sheet": cmd_sheet, "write": cmd_write}[args.cmd](args)


if __name__ == "__main__":
    main()
