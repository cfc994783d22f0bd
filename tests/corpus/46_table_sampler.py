# corpus: table library with a sampler: sample_shape picks a base kind with random.choice over a tuple, calls one of two library functions, stacks a top; module-level tuple constants, keyword arguments
# expect: ok
from typing import List
import random

BASE_KINDS = ("legs", "panels")
TOP_RANGE = (0.04, 0.09)


def leg_and_rail_base(CF: CoordFrame, leg_size: float = 0.06, rail_height: float = 0.12,
                      num_rails: int = 2) -> List[Part]:
    """
    Description: Four legs with rails between their tops: two long rails (front and back) and,
        for four rails, two short ones at the ends as well.
    Parts:
        legs: four legs.
        rails: two or four rails under the top.
        Valid options: [6, 8]
    Parameters:
        leg_size (float): leg side as a fraction of the frame width, range [0.03, 0.15].
        rail_height (float): rail height as a fraction of the frame height, range [0.05, 0.3].
        num_rails (int): number of rails, range [2, 4].
    """
    if num_rails not in (2, 3, 4):
        raise ValueError("num_rails must be 2, 3 or 4")
    s = min(CF.width * leg_size, CF.depth * 0.3)
    rh = CF.height * rail_height
    y = CF.y_pos + CF.height / 2 - rh / 2
    parts = [make_part("leg", s, CF.height, s, CF.x_pos + sx * (CF.width - s) / 2, CF.y_pos,
                       CF.z_pos + sz * (CF.depth - s) / 2) for sx in (-1, 1) for sz in (-1, 1)]
    t = s * 0.5
    for sz in (-1, 1):
        parts.append(make_part("long_rail", CF.width - 2 * s, rh, t, CF.x_pos, y, CF.z_pos + sz * (CF.depth - t) / 2))
    if num_rails >= 3:  # three rails rounds up to four: an end rail alone looks odd
        for sx in (-1, 1):
            parts.append(make_part("end_rail", t, rh, CF.depth - 2 * s, CF.x_pos + sx * (CF.width - t) / 2, y, CF.z_pos))
    return parts


def panel_base(CF: CoordFrame, panel_thickness: float = 0.06, has_stretcher: bool = True) -> List[Part]:
    """
    Description: Two solid end panels as legs, optionally joined by a stretcher near the floor.
    Parts:
        panels: left and right end panels.
        stretcher: optional low stretcher.
        Valid options: [2, 3]
    Parameters:
        panel_thickness (float): panel thickness as a fraction of the frame width, range [0.02, 0.12].
        has_stretcher (bool): adds a low stretcher between the panels.
    """
    pt = CF.width * panel_thickness
    parts = [make_part(f"end_panel_{i}", pt, CF.height, CF.depth, CF.x_pos + sx * (CF.width - pt) / 2, CF.y_pos, CF.z_pos)
             for i, sx in enumerate((-1, 1))]
    if has_stretcher:
        sh = CF.height * 0.08
        parts.append(make_part("stretcher", CF.width - 2 * pt, sh, CF.depth * 0.2, CF.x_pos,
                               CF.y_pos - CF.height / 2 + CF.height * 0.15, CF.z_pos))
    return parts


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    top_h = G_CF.height * random.uniform(TOP_RANGE[0], TOP_RANGE[1])
    overhang = random.uniform(0.0, 0.06) * min(G_CF.width, G_CF.depth)
    base_h = G_CF.height - top_h
    base_cf = CoordFrame(G_CF.width - 2 * overhang, base_h, G_CF.depth - 2 * overhang,
                         G_CF.x_pos, G_CF.y_pos - G_CF.height / 2 + base_h / 2, G_CF.z_pos)
    kind = random.choice(BASE_KINDS)
    if kind == "legs":
        base = leg_and_rail_base(base_cf, leg_size=random.uniform(0.04, 0.1), num_rails=random.choice([2, 4]))
    else:
        base = panel_base(base_cf, panel_thickness=random.uniform(0.03, 0.08), has_stretcher=random.randint(0, 1) == 1)
    top = make_part("table_top", G_CF.width, top_h, G_CF.depth, G_CF.x_pos, G_CF.y_pos + G_CF.height / 2 - top_h / 2, G_CF.z_pos)
    return [top] + base
