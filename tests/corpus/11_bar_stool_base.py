# corpus: bar stool base: chained comparisons in validation with raise ValueError, nested loops, f"{h:.2f}" names, range with a step, footrest rings
# expect: ok
from typing import List


def bar_stool_base(CF: CoordFrame, leg_width: float = 0.09, num_rings: int = 2,
                   ring_height: float = 0.3, ring_spacing: float = 0.25) -> List[Part]:
    """
    Description: A tall bar stool base: four legs at the corners tied by one or more square
        foot rings, the lowest at the given height and the others stacked above it.
    Parts:
        legs: four tall legs.
        rings: four bars per foot ring, one on each side.
        Valid options: [4 + 4 * num_rings]
    Parameters:
        leg_width (float): leg side as a fraction of the frame width, range [0.04, 0.2].
        num_rings (int): number of foot rings, range [1, 3].
        ring_height (float): height of the lowest ring as a fraction of the frame height, range [0.1, 0.5].
        ring_spacing (float): vertical distance between rings as a fraction of the frame height, range [0.1, 0.3].
    """
    if not 0.0 < ring_height < 1.0:
        raise ValueError(f"ring_height must lie strictly between 0 and 1, got {ring_height}")
    if not 1 <= num_rings <= 3:
        raise ValueError("num_rings must be 1, 2 or 3")
    lw = CF.width * leg_width
    ld = lw if lw < CF.depth * 0.3 else CF.depth * 0.3
    floor = CF.y_pos - CF.height / 2
    parts = []
    xs = (CF.x_pos - CF.width / 2 + lw / 2, CF.x_pos + CF.width / 2 - lw / 2)
    zs = (CF.z_pos - CF.depth / 2 + ld / 2, CF.z_pos + CF.depth / 2 - ld / 2)
    for x in xs:
        for z in zs:
            parts.append(make_part("leg", lw, CF.height, ld, x, CF.y_pos, z))
    bar = lw * 0.5
    heights = []
    h = ring_height
    for _ in range(0, 2 * num_rings, 2):
        # keep the rings under the seat even when the spacing is large
        heights.append(min(h, 0.95))
        h += ring_spacing
    for h in heights:
        y = floor + CF.height * h - bar / 2
        tag = f"{h:.2f}"
        for z in zs:
            parts.append(make_part(f"ring_{tag}_x", CF.width - 2 * lw, bar, bar, CF.x_pos, y, z))
        for x in xs:
            parts.append(make_part(f"ring_{tag}_z", bar, bar, CF.depth - 2 * ld, x, y, CF.z_pos))
    return parts
