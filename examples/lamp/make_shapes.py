"""Writes shapes/lamp_*.json: hand-authored, part-labelled lamp seed shapes.

There is no public part-labelled lamp data set to draw from, so the seed shapes are authored
here from a handful of design parameters each (sizes in centimetres, y up from the floor or
down from the ceiling, +z front).  Each design lists its components: a frame box (x0, x1, y0,
y1, z0, z1) and the parameters of one kind of assembly, or a single labelled part.  The builders
below lay out the boxes of each assembly; the shape is then normalised as docs/seed-format.md
says (bounding box centred at the origin, farthest corner at radius 1) and written out.

This is an ordinary Python script (not a shapedsl library): run it from anywhere with
    python examples/lamp/make_shapes.py
"""
import json
import math
import os

LICENSE = "authored for shapedsl examples (CC0)"


def box(label, x0, x1, y0, y1, z0, z1):
    return (label, x0, x1, y0, y1, z0, z1)


def centred(label, cx, cz, w, d, y0, y1):
    return box(label, cx - w / 2, cx + w / 2, y0, y1, cz - d / 2, cz + d / 2)


# ---------------------------------------------------------------- assemblies

def tiers(fr, n, taper):
    x0, x1, y0, y1, z0, z1 = fr
    cx, cz = (x0 + x1) / 2, (z0 + z1) / 2
    h = (y1 - y0) / n
    out = []
    for i in range(n):
        s = 1.0 - taper * i / (n - 1)
        out.append(centred("lamp_base_part", cx, cz, (x1 - x0) * s, (z1 - z0) * s, y0 + i * h, y0 + (i + 1) * h))
    return out


def pole(fr, n, seg_w, collar):
    x0, x1, y0, y1, z0, z1 = fr
    cx, cz = (x0 + x1) / 2, (z0 + z1) / 2
    w, d, h = x1 - x0, z1 - z0, y1 - y0
    ch = collar * h
    rh = (h - (n - 1) * ch) / n
    out = []
    y = y0
    for i in range(n):
        out.append(centred("lamp_pole", cx, cz, w * seg_w, d * seg_w, y, y + rh))
        y += rh
        if i < n - 1:
            out.append(centred("lamp_pole", cx, cz, w, d, y, y + ch))
            y += ch
    return out


def head(fr, shade_h, bulb_w, style):
    x0, x1, y0, y1, z0, z1 = fr
    cx, cz = (x0 + x1) / 2, (z0 + z1) / 2
    w, d, h = x1 - x0, z1 - z0, y1 - y0
    sy0 = y1 - shade_h * h
    bulb_top = (sy0 + y1) / 2
    out = []
    if style == "open":
        ww, wd = 0.1 * w, 0.1 * d
        out.append(box("lamp_shade", x0, x1, sy0, y1, z1 - wd, z1))
        out.append(box("lamp_shade", x0, x1, sy0, y1, z0, z0 + wd))
        out.append(box("lamp_shade", x0, x0 + ww, sy0, y1, z0 + wd, z1 - wd))
        out.append(box("lamp_shade", x1 - ww, x1, sy0, y1, z0 + wd, z1 - wd))
        bar = 0.1 * (y1 - sy0)
        out.append(centred("lamp_shade", cx, cz, w - 2 * ww, d * bulb_w, bulb_top - bar, bulb_top))
    else:
        out.append(box("lamp_shade", x0, x1, sy0, y1, z0, z1))
    out.append(centred("light_bulb", cx, cz, w * bulb_w, d * bulb_w, y0, bulb_top))
    return out


def chain(fr, n, t):
    x0, x1, y0, y1, z0, z1 = fr
    cx, cz = (x0 + x1) / 2, (z0 + z1) / 2
    w, d = x1 - x0, z1 - z0
    h = (y1 - y0) / n
    out = []
    for i in range(n):
        lw, ld = (w, d * t) if i % 2 == 0 else (w * t, d)
        out.append(centred("chain", cx, cz, lw, ld, y1 - (i + 1) * h, y1 - i * h))
    return out


def arms(fr, n, hub, arm_h, bulb):
    """Hub, then arms, then bulbs; the tips lie on an ellipse fitted into the frame."""
    x0, x1, y0, y1, z0, z1 = fr
    w, d, h = x1 - x0, z1 - z0, y1 - y0
    bw, bd = bulb * w, bulb * d
    ah = arm_h * h
    us = [math.sin(2 * math.pi * i / n) for i in range(n)]
    vs = [math.cos(2 * math.pi * i / n) for i in range(n)]

    def xz(u, v):
        return (x0 + bw / 2 + (u - min(us)) / (max(us) - min(us)) * (w - bw),
                z0 + bd / 2 + (v - min(vs)) / (max(vs) - min(vs)) * (d - bd))

    hx, hz = xz(0.0, 0.0)
    out = [centred("lamp_pole", hx, hz, hub * w, hub * d, y0, y1)]
    bulbs = []
    for u, v in zip(us, vs):
        tx, tz = xz(u, v)
        out.append(box("lamp_arm", min(hx, tx) - bw / 4, max(hx, tx) + bw / 4, y0, y0 + ah,
                       min(hz, tz) - bd / 4, max(hz, tz) + bd / 4))
        bulbs.append(centred("light_bulb", tx, tz, bw, bd, y0 + ah, y1))
    return out + bulbs


def hub_offset(w, d, n, bulb):
    """Where the hub of an arms assembly sits relative to the centre of its frame."""
    sample = arms((-w / 2, w / 2, 0.0, 1.0, -d / 2, d / 2), n, 0.1, 0.1, bulb)[0]
    return (sample[1] + sample[2]) / 2, (sample[5] + sample[6]) / 2


BUILDERS = {
    "stacked_base": lambda fr, p: tiers(fr, p["num_tiers"], p["taper"]),
    "segmented_pole": lambda fr, p: pole(fr, p["num_segments"], p["segment_width"], p["collar_height"]),
    "shade_with_bulb": lambda fr, p: head(fr, p["shade_height"], p["bulb_width"], p["shade_style"]),
    "hanging_chain": lambda fr, p: chain(fr, p["num_links"], p["link_thickness"]),
    "chandelier_arms": lambda fr, p: arms(fr, p["num_arms"], p["hub_width"], p["arm_height"], p["bulb_width"]),
}


def frame(cx, cz, w, d, y0, y1):
    return (cx - w / 2, cx + w / 2, y0, y1, cz - d / 2, cz + d / 2)


# ---------------------------------------------------------------- designs

def floor_lamp(base, pole_, shade):
    """base = (w, h, d, tiers, taper); pole_ = (w, h, segs, seg_w, collar); shade = (w, h, d, shade_h, bulb, style)."""
    bw, bh, bd, nt, tp = base
    pw, ph, ns, sw, ch = pole_
    sw_, sh, sd, shh, bb, st = shade
    return [
        ("stacked_base", frame(0, 0, bw, bd, 0, bh), {"num_tiers": nt, "taper": tp}),
        ("segmented_pole", frame(0, 0, pw, pw, bh, bh + ph), {"num_segments": ns, "segment_width": sw, "collar_height": ch}),
        ("shade_with_bulb", frame(0, 0, sw_, sd, bh + ph, bh + ph + sh), {"shade_height": shh, "bulb_width": bb, "shade_style": st}),
    ]


def desk_lamp(base, pole_, reach, shade):
    """A base, an upright neck, a horizontal arm reaching forward and a head hanging from its tip."""
    bw, bh, bd, nt, tp = base
    pw, ph, ns, sw, ch = pole_
    sw_, sh, sd, shh, bb, st = shade
    top = bh + ph
    arm = centred("lamp_arm", 0, (reach - pw / 2) / 2, pw, reach + pw / 2, top, top + pw)
    tip_z = reach - sd / 2
    return [
        ("stacked_base", frame(0, 0, bw, bd, 0, bh), {"num_tiers": nt, "taper": tp}),
        ("segmented_pole", frame(0, 0, pw, pw, bh, top), {"num_segments": ns, "segment_width": sw, "collar_height": ch}),
        ("part", arm),
        ("shade_with_bulb", frame(0, tip_z, sw_, sd, top - sh, top), {"shade_height": shh, "bulb_width": bb, "shade_style": st}),
    ]


def pendant(ceiling, canopy, chain_, shade):
    """canopy = (w, h) or None; chain_ = (w, h, links, thickness); shade = (w, h, d, shade_h, bulb, style)."""
    comps = []
    y = ceiling
    if canopy is not None:
        comps.append(("part", centred("lamp_base_part", 0, 0, canopy[0], canopy[0], y - canopy[1], y)))
        y -= canopy[1]
    cw, chh, nl, t = chain_
    comps.append(("hanging_chain", frame(0, 0, cw, cw, y - chh, y), {"num_links": nl, "link_thickness": t}))
    y -= chh
    sw_, sh, sd, shh, bb, st = shade
    comps.append(("shade_with_bulb", frame(0, 0, sw_, sd, y - sh, y), {"shade_height": shh, "bulb_width": bb, "shade_style": st}))
    return comps


def chandelier(ceiling, canopy, chain_, body):
    """body = (w, h, d, arms, hub, arm_h, bulb); the chain and canopy hang straight above the hub."""
    w, h, d, n, hub, ah, bulb = body
    ox, oz = hub_offset(w, d, n, bulb)
    comps = []
    y = ceiling
    if canopy is not None:
        comps.append(("part", centred("lamp_base_part", 0, 0, canopy[0], canopy[0], y - canopy[1], y)))
        y -= canopy[1]
    cw, chh, nl, t = chain_
    comps.append(("hanging_chain", frame(0, 0, cw, cw, y - chh, y), {"num_links": nl, "link_thickness": t}))
    y -= chh
    comps.append(("chandelier_arms", frame(-ox, -oz, w, d, y - h, y),
                  {"num_arms": n, "hub_width": hub, "arm_height": ah, "bulb_width": bulb}))
    return comps


def candelabra(base, pole_, body):
    bw, bh, bd, nt, tp = base
    pw, ph, ns, sw, ch = pole_
    w, h, d, n, hub, ah, bulb = body
    ox, oz = hub_offset(w, d, n, bulb)
    top = bh + ph
    return [
        ("stacked_base", frame(0, 0, bw, bd, 0, bh), {"num_tiers": nt, "taper": tp}),
        ("segmented_pole", frame(0, 0, pw, pw, bh, top), {"num_segments": ns, "segment_width": sw, "collar_height": ch}),
        ("chandelier_arms", frame(-ox, -oz, w, d, top, top + h),
         {"num_arms": n, "hub_width": hub, "arm_height": ah, "bulb_width": bulb}),
    ]


DESIGNS = [
    ("lamp_a01", "floor lamp: two-tier round base, two-piece pole, tall solid drum shade over the bulb",
     floor_lamp((30, 4, 30, 2, 0.4), (3, 140, 2, 0.5, 0.03), (40, 32, 40, 1.0, 0.3, "solid"))),
    ("lamp_a02", "floor lamp: three-tier base, three-piece pole, open drum shade with a spider",
     floor_lamp((34, 6, 34, 3, 0.5), (3.5, 150, 3, 0.45, 0.02), (46, 36, 46, 1.0, 0.25, "open"))),
    ("lamp_a03", "floor lamp on an oblong base; the bulb shows below a short rectangular shade",
     floor_lamp((36, 5, 26, 2, 0.3), (2.5, 120, 2, 0.6, 0.04), (34, 40, 30, 0.75, 0.35, "solid"))),
    ("lamp_a04", "floor lamp: four-tier stepped base, four-piece pole, solid shade",
     floor_lamp((32, 8, 32, 4, 0.6), (4, 130, 4, 0.5, 0.025), (40, 30, 40, 0.9, 0.3, "solid"))),
    ("lamp_a05", "desk lamp: small two-tier base, neck, forward arm, head hanging from the arm",
     desk_lamp((16, 3, 16, 2, 0.3), (2, 35, 2, 0.6, 0.05), 27, (12, 10, 12, 0.7, 0.4, "solid"))),
    ("lamp_a06", "desk lamp with a long arm and an open shade",
     desk_lamp((18, 4.5, 18, 3, 0.5), (2.4, 42, 3, 0.5, 0.04), 31, (16, 12, 16, 0.8, 0.3, "open"))),
    ("lamp_a07", "table lamp: two-tier base, short neck, solid shade",
     floor_lamp((20, 4, 20, 2, 0.5), (3, 30, 2, 0.5, 0.06), (28, 22, 28, 1.0, 0.35, "solid"))),
    ("lamp_a08", "pendant lamp: ceiling canopy, five-link chain, bell shade with the bulb below",
     pendant(200, (12, 2), (2, 40, 5, 0.3), (30, 20, 30, 0.6, 0.35, "solid"))),
    ("lamp_a09", "pendant lamp on a long eight-link chain with an open drum shade",
     pendant(200, (14, 3), (2.5, 60, 8, 0.4), (40, 26, 40, 0.85, 0.3, "open"))),
    ("lamp_a10", "pendant lamp without canopy: three-link chain and a solid shade",
     pendant(200, None, (3, 24, 3, 0.35), (24, 30, 24, 0.8, 0.4, "solid"))),
    ("lamp_a11", "chandelier: canopy, three-link chain, four arms with upright bulbs",
     chandelier(250, (14, 3), (3, 30, 3, 0.4), (70, 30, 70, 4, 0.12, 0.12, 0.12))),
    ("lamp_a12", "chandelier with five arms on a short two-link chain",
     chandelier(250, (12, 2), (2.5, 16, 2, 0.5), (80, 36, 76, 5, 0.12, 0.1, 0.12))),
    ("lamp_a13", "six-arm chandelier hanging from a three-link chain, no canopy",
     chandelier(250, None, (3, 36, 3, 0.3), (90, 40, 80, 6, 0.1, 0.1, 0.1))),
    ("lamp_a14", "table candelabra: two-tier base, two-piece stem, three arms with candle bulbs",
     candelabra((20, 3, 20, 2, 0.4), (3, 40, 2, 0.5, 0.05), (40, 18, 36, 3, 0.1, 0.15, 0.12))),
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
        out.append({"id": sid, "category": "lamp", "source": "authored", "license": LICENSE,
                    "parts": parts, "normalization": norm, "description": text, "_components": comps})
    return out


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    os.makedirs(os.path.join(here, "shapes"), exist_ok=True)
    for shape in all_shapes():
        shape = {k: v for k, v in shape.items() if not k.startswith("_")}
        with open(os.path.join(here, "shapes", shape["id"] + ".json"), "w") as f:
            f.write(dumps(shape))


def dumps(shape):
    """JSON with one part per line, numbers at full precision."""
    lines = ["{"]
    for key in ["id", "category", "source", "license"]:
        lines.append("  %s: %s," % (json.dumps(key), json.dumps(shape[key])))
    lines.append('  "parts": [')
    rows = ["    " + json.dumps(p) for p in shape["parts"]]
    lines.append(",\n".join(rows))
    lines.append("  ],")
    lines.append('  "normalization": %s,' % json.dumps(shape["normalization"]))
    lines.append('  "description": %s' % json.dumps(shape["description"]))
    lines.append("}")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
