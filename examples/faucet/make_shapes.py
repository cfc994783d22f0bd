"""Writes shapes/faucet_*.json: hand-authored, part-labelled faucet seed shapes.

There is no public part-labelled faucet data set to draw from, so the seed shapes are authored
here from a handful of design parameters each (sizes in centimetres; y up from the deck or the
bottom of the wall plate, +z front towards the user, +x right).  Each design lists its
components: a frame box (x0, x1, y0, y1, z0, z1) and the parameters of one kind of assembly, or
a single labelled part.  The builders below lay out the boxes of each assembly; the shape is
then normalised as docs/seed-format.md says (bounding box centred at the origin, farthest
corner at radius 1) and written out.

This is an ordinary Python script (not a shapedsl library): run it from anywhere with
    python examples/faucet/make_shapes.py
"""
import json
import math
import os

LICENSE = "authored for shapedsl examples (CC0)"


def box(label, x0, x1, y0, y1, z0, z1):
    return (label, x0, x1, y0, y1, z0, z1)


# ---------------------------------------------------------------- assemblies

def spout_boxes(fr, p):
    x0, x1, y0, y1, z0, z1 = fr
    td = p["tube_depth"] * (z1 - z0)
    rh = p["run_height"] * (y1 - y0)
    out = [box("tube", x0, x1, y0, y1 - rh, z0, z0 + td),
           box("spout", x0, x1, y1 - rh, y1, z0, z1)]
    if p["has_outlet"]:
        oh = p["outlet_height"] * (y1 - y0)
        out.append(box("spout", x0, x1, y1 - rh - oh, y1 - rh, z1 - td, z1))
    return out


def handle_boxes(fr, p):
    x0, x1, y0, y1, z0, z1 = fr
    hw = p["handle_width"] * (x1 - x0)
    zc, d = (z0 + z1) / 2, z1 - z0
    out = []
    for a, b in [(x0, x0 + hw), (x1 - hw, x1)]:
        if p["handle_style"] == "knob":
            out.append(box("switch", a, b, y0, y1, z0, z1))
        else:
            ys = y0 + p["stem_height"] * (y1 - y0)
            q = hw / 4
            out.append(box("switch", a + q, b - q, y0, ys, zc - d / 4, zc + d / 4))
            out.append(box("switch", a, b, ys, y1, z0, z1))
    return out


def lever_boxes(fr, p):
    x0, x1, y0, y1, z0, z1 = fr
    yb = y1 - p["lever_height"] * (y1 - y0)
    keep = 1 - p["lever_length"]
    lw = p["lever_width"]
    xc, zc = (x0 + x1) / 2, (z0 + z1) / 2
    w, d = x1 - x0, z1 - z0
    direction = p["direction"]
    if direction in ("back", "front"):
        if direction == "back":
            body = box("switch", x0, x1, y0, yb, z1 - keep * d, z1)
        else:
            body = box("switch", x0, x1, y0, yb, z0, z0 + keep * d)
        lever = box("switch", xc - lw * w / 2, xc + lw * w / 2, yb, y1, z0, z1)
    else:
        if direction == "right":
            body = box("switch", x0, x0 + keep * w, y0, yb, z0, z1)
        else:
            body = box("switch", x1 - keep * w, x1, y0, yb, z0, z1)
        lever = box("switch", x0, x1, yb, y1, zc - lw * d / 2, zc + lw * d / 2)
    return [body, lever]


def plate_boxes(fr, p):
    x0, x1, y0, y1, z0, z1 = fr
    n = p["num_mounts"]
    yp = y0 + p["plate_height"] * (y1 - y0)
    slot = (x1 - x0) / n
    zc, md = (z0 + z1) / 2, p["mount_depth"] * (z1 - z0)
    out = [box("surface_base", x0, x1, y0, yp, z0, z1)]
    for i in range(n):
        c = x0 + (i + 0.5) * slot
        mw = p["mount_width"] * slot
        out.append(box("surface_base", c - mw / 2, c + mw / 2, yp, y1, zc - md / 2, zc + md / 2))
    return out


def wall_boxes(fr, p):
    x0, x1, y0, y1, z0, z1 = fr
    n = p["num_supports"]
    zp = z0 + p["plate_depth"] * (z1 - z0)
    slot = (x1 - x0) / n
    yc, sh = (y0 + y1) / 2, p["support_size"] * (y1 - y0)
    out = [box("surface_base", x0, x1, y0, y1, z0, zp)]
    for i in range(n):
        c = x0 + (i + 0.5) * slot
        sw = p["support_size"] * slot
        out.append(box("horizontal_support", c - sw / 2, c + sw / 2, yc - sh / 2, yc + sh / 2, zp, z1))
    return out


BUILDERS = {"spout": spout_boxes, "handle_pair": handle_boxes, "single_lever": lever_boxes,
            "base_plate": plate_boxes, "wall_mount": wall_boxes}


def span(x0, x1, y0, y1, z0, z1):
    return (x0, x1, y0, y1, z0, z1)


def spout_p(td, rh, oh, outlet=True):
    return {"tube_depth": td, "run_height": rh, "outlet_height": oh, "has_outlet": outlet}


def plate_p(n, ph, mw, md):
    return {"num_mounts": n, "plate_height": ph, "mount_width": mw, "mount_depth": md}


def lever_p(length, height, width, direction):
    return {"lever_length": length, "lever_height": height, "lever_width": width, "direction": direction}


def handles_p(hw, style, stem):
    return {"handle_width": hw, "handle_style": style, "stem_height": stem}


def wall_p(n, pd, size):
    return {"num_supports": n, "plate_depth": pd, "support_size": size}


# ---------------------------------------------------------------- designs

DESIGNS = [
    ("faucet_a01", "single-lever basin mixer: round deck plate with one collar, spout, lever on top pointing back", [
        ("base_plate", span(-3, 3, 0, 2, -4, 4), plate_p(1, 0.4, 0.6, 0.5)),
        ("spout", span(-1.5, 1.5, 2, 14, -2, 10), spout_p(0.25, 0.2, 0.15)),
        ("single_lever", span(-1.5, 1.5, 14, 17, -5, 1), lever_p(0.5, 0.3, 0.5, "back")),
    ]),
    ("faucet_a02", "waterfall basin mixer: wide flat spout without outlet, lever on top pointing right", [
        ("base_plate", span(-3.5, 3.5, 0, 1.5, -4.5, 4.5), plate_p(1, 0.5, 0.7, 0.6)),
        ("spout", span(-2, 2, 1.5, 11.5, -2.1, 11.9), spout_p(0.3, 0.15, 0.3, False)),
        ("single_lever", span(-2, 6, 11.5, 14.5, -2.1, 2.1), lever_p(0.5, 0.35, 0.5, "right")),
    ]),
    ("faucet_a03", "basin mixer with a side lever: two-collar deck, spout on the left, lever on the right pointing front", [
        ("base_plate", span(-8, 8, 0, 2, -3.5, 3.5), plate_p(2, 0.5, 0.5, 0.6)),
        ("spout", span(-5.5, -2.5, 2, 13, -1.5, 11), spout_p(0.24, 0.2, 0.2)),
        ("single_lever", span(2, 6, 2, 9, -2, 6), lever_p(0.6, 0.2, 0.35, "front")),
    ]),
    ("faucet_a04", "two-handle basin faucet with cross handles on a three-collar deck", [
        ("base_plate", span(-9, 9, 0, 2, -3, 3), plate_p(3, 0.5, 0.5, 0.7)),
        ("handle_pair", span(-8, 8, 2, 8, -2, 2), handles_p(0.25, "cross", 0.6)),
        ("spout", span(-1.25, 1.25, 2, 12, -1.5, 10), spout_p(0.26, 0.2, 0.15)),
    ]),
    ("faucet_a05", "two-handle basin faucet with knob handles", [
        ("base_plate", span(-10.5, 10.5, 0, 2.5, -3.5, 3.5), plate_p(3, 0.4, 0.5, 0.6)),
        ("handle_pair", span(-9.25, 9.25, 2.5, 6.5, -2.1, 2.1), handles_p(4.5 / 18.5, "knob", 0.5)),
        ("spout", span(-1.5, 1.5, 2.5, 11.5, -1.6, 9.4), spout_p(0.3, 0.22, 0.2)),
    ]),
    ("faucet_a06", "two-handle faucet with cross handles and a waterfall spout", [
        ("base_plate", span(-12, 12, 0, 2, -4, 4), plate_p(3, 0.5, 0.4, 0.5)),
        ("handle_pair", span(-10.5, 10.5, 2, 9, -2.5, 2.5), handles_p(5 / 21, "cross", 0.5)),
        ("spout", span(-1.5, 1.5, 2, 10, -1.8, 10.2), spout_p(0.3, 0.25, 0.2, False)),
    ]),
    ("faucet_a07", "wall-mounted faucet: plate with two inlet supports, knob handles on them, spout from the wall", [
        ("wall_mount", span(-10, 10, 0, 8, 0, 6), wall_p(2, 1 / 6, 0.3)),
        ("handle_pair", span(-7, 7, 2.5, 5.5, 6, 8.5), handles_p(4 / 14, "knob", 0.5)),
        ("spout", span(-1.2, 1.2, 1, 5, 1, 16), spout_p(0.15, 0.4, 0.3)),
    ]),
    ("faucet_a08", "wall-mounted faucet with cross handles on two supports and a long wall spout", [
        ("wall_mount", span(-12, 12, 0, 10, 0, 5), wall_p(2, 0.2, 0.25)),
        ("handle_pair", span(-8.2, 8.2, 3.75, 8.75, 5, 8), handles_p(4.4 / 16.4, "cross", 0.5)),
        ("spout", span(-1.5, 1.5, 1, 6, 1, 19), spout_p(0.12, 0.35, 0.3)),
    ]),
    ("faucet_a09", "wall-mounted single-lever mixer: one support carrying a forward lever, spout below it", [
        ("wall_mount", span(-6, 6, 0, 20, 0, 6), wall_p(1, 0.15, 0.3)),
        ("single_lever", span(-1.8, 1.8, 7, 11, 6, 12), lever_p(0.5, 0.25, 0.4, "front")),
        ("spout", span(-1.5, 1.5, 1, 5, 0.9, 16), spout_p(0.15, 0.4, 0.35)),
    ]),
    ("faucet_a10", "tall kitchen mixer: one-collar deck, high riser with a long run, side lever on the right", [
        ("base_plate", span(-3.5, 3.5, 0, 1.5, -3.5, 3.5), plate_p(1, 0.4, 0.7, 0.7)),
        ("spout", span(-1.75, 1.75, 1.5, 36, -1.75, 22), spout_p(3.5 / 23.75, 3.5 / 34.5, 0.25)),
        ("single_lever", span(1.75, 8.75, 14, 18, -1.75, 1.75), lever_p(0.6, 0.3, 0.4, "right")),
    ]),
    ("faucet_a11", "tall kitchen faucet on a two-collar deck with a separate lever pointing back", [
        ("base_plate", span(-8, 8, 0, 2, -3.5, 3.5), plate_p(2, 0.45, 0.55, 0.65)),
        ("spout", span(-5.5, -2.5, 2, 32, -1.5, 20), spout_p(3 / 21.5, 0.1, 0.3)),
        ("single_lever", span(2.25, 5.75, 2, 10, -6, 2), lever_p(0.55, 0.25, 0.5, "back")),
    ]),
    ("faucet_a12", "bridge kitchen faucet: two collars, cross handles joined by a horizontal bridge, spout on the bridge", [
        ("base_plate", span(-12, 12, 0, 2, -3, 3), plate_p(2, 0.5, 0.3, 0.6)),
        ("handle_pair", span(-8, 8, 2, 12, -1.8, 1.8), handles_p(0.25, "cross", 0.55)),
        ("part", box("horizontal_support", -6, 6, 5, 6.5, -0.9, 0.9)),
        ("spout", span(-1.25, 1.25, 6.5, 30, -0.9, 18.35), spout_p(1.8 / 19.25, 0.1, 0.25)),
    ]),
    ("faucet_a13", "pull-down kitchen mixer: tall riser, long drooping outlet, lever on the left side", [
        ("base_plate", span(-4, 4, 0, 2, -4, 4), plate_p(1, 0.35, 0.6, 0.6)),
        ("spout", span(-2.25, 2.25, 2, 40, -2.25, 20), spout_p(4.5 / 22.25, 0.12, 0.45)),
        ("single_lever", span(-10.25, -2.25, 20, 24, -2.25, 2.25), lever_p(0.65, 0.3, 0.45, "left")),
    ]),
]


def build(design):
    """The boxes of one design and the component list (name, params, part indices)."""
    boxes, comps = [], []
    for c in design:
        if c[0] == "part":
            comps.append(("part", {"label": c[1][0]}, [len(boxes)]))
            boxes.append(c[1])
        else:
            name, fr, params = c
            made = BUILDERS[name](fr, params)
            comps.append((name, dict(params, frame=fr), list(range(len(boxes), len(boxes) + len(made)))))
            boxes.extend(made)
    return boxes, comps


def normalise(boxes):
    lo = [min(b[1] for b in boxes), min(b[3] for b in boxes), min(b[5] for b in boxes)]
    hi = [max(b[2] for b in boxes), max(b[4] for b in boxes), max(b[6] for b in boxes)]
    c = [(a + b) / 2 for a, b in zip(lo, hi)]
    # the farthest corner of any part box goes to radius 1
    radius = max(math.sqrt((max(abs(b[1] - c[0]), abs(b[2] - c[0]))) ** 2
                           + (max(abs(b[3] - c[1]), abs(b[4] - c[1]))) ** 2
                           + (max(abs(b[5] - c[2]), abs(b[6] - c[2]))) ** 2) for b in boxes)
    scale = 1.0 / radius
    parts = []
    for label, x0, x1, y0, y1, z0, z1 in boxes:
        parts.append({"label": label,
                      "center": [((x0 + x1) / 2 - c[0]) * scale, ((y0 + y1) / 2 - c[1]) * scale,
                                 ((z0 + z1) / 2 - c[2]) * scale],
                      "size": [(x1 - x0) * scale, (y1 - y0) * scale, (z1 - z0) * scale]})
    return parts, {"center": c, "scale": scale}


def all_shapes():
    out = []
    for sid, text, design in DESIGNS:
        boxes, comps = build(design)
        parts, norm = normalise(boxes)
        out.append({"id": sid, "category": "faucet", "source": "authored", "license": LICENSE,
                    "parts": parts, "normalization": norm, "description": text, "_components": comps})
    return out


def dumps(shape):
    """JSON with one part per line, numbers at full precision."""
    lines = ["{"]
    for key in ["id", "category", "source", "license"]:
        lines.append("  %s: %s," % (json.dumps(key), json.dumps(shape[key])))
    lines.append('  "parts": [')
    lines.append(",\n".join("    " + json.dumps(p) for p in shape["parts"]))
    lines.append("  ],")
    lines.append('  "normalization": %s,' % json.dumps(shape["normalization"]))
    lines.append('  "description": %s' % json.dumps(shape["description"]))
    lines.append("}")
    return "\n".join(lines) + "\n"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    os.makedirs(os.path.join(here, "shapes"), exist_ok=True)
    for shape in all_shapes():
        shape = {k: v for k, v in shape.items() if not k.startswith("_")}
        with open(os.path.join(here, "shapes", shape["id"] + ".json"), "w") as f:
            f.write(dumps(shape))


if __name__ == "__main__":
    main()
