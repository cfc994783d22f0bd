# corpus: table lamp: tapered shade as stacked tiers (linear interpolation in a list comprehension), math.pi and math.sqrt for an equal-area square base, optional finial, CF.dimensions and CF.position unpacked
# expect: ok
from typing import List
import math


def table_lamp(CF: CoordFrame, base_radius: float = 0.3, base_height: float = 0.06,
               shade_height: float = 0.45, shade_taper: float = 0.6, num_tiers: int = 4,
               has_finial: bool = True) -> List[Part]:
    """
    Description: A table lamp: a round base (shown as the square of equal area), a thin stem
        and a tapered drum shade built from stacked tiers that get narrower towards the top,
        with an optional finial on top of the shade.
    Parts:
        base: the lamp base on the table.
        stem: the stem from the base up into the shade.
        shade: num_tiers tiers of the shade.
        finial: optional knob on top.
        Valid options: [num_tiers + 2 + (1 if has_finial else 0)]
    Parameters:
        base_radius (float): base radius as a fraction of the frame width, range [0.1, 0.5].
        base_height (float): base height as a fraction of the frame height, range [0.02, 0.15].
        shade_height (float): shade height as a fraction of the frame height, range [0.2, 0.6].
        shade_taper (float): top width of the shade relative to its bottom width, range [0.3, 1.0].
        num_tiers (int): number of tiers the shade is built from, range [1, 8].
        has_finial (bool): adds a finial on top of the shade.
    """
    W, H, D = CF.dimensions
    cx, cy, cz = CF.position
    floor = cy - H / 2
    top = cy + H / 2
    bh = H * base_height
    r = W * base_radius
    base_side = min(r * math.sqrt(math.pi), W, D)
    fin_h = CF.height * 0.04 if has_finial else 0.0
    sh = CF.height * shade_height
    shade_top = top - fin_h
    shade_bottom = shade_top - sh
    tier_h = sh / num_tiers
    # tier i runs from the bottom (i = 0, full width) to the top (narrowest)
    fracs = [1.0 - (1.0 - shade_taper) * i / max(num_tiers - 1, 1) for i in range(num_tiers)]
    stem_w = min(CF.width, CF.depth) * 0.05
    stem_h = shade_bottom + tier_h - (floor + bh)
    parts = [
        make_part("base", base_side, bh, base_side, cx, floor + bh / 2, cz),
        make_part("stem", stem_w, stem_h, stem_w, CF.x_pos, floor + bh + stem_h / 2, CF.z_pos),
    ]
    for i, f in enumerate(fracs):
        parts.append(make_part(f"shade_tier_{i}", CF.width * f, tier_h, CF.depth * f, CF.x_pos,
                               shade_bottom + tier_h * (i + 0.5), CF.z_pos))
    if has_finial:
        parts.append(make_part("finial", stem_w * 1.5, fin_h, stem_w * 1.5, CF.x_pos, top - fin_h / 2, CF.z_pos))
    return parts
