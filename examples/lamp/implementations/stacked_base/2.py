from typing import List


def _tier_scale(index: int, count: int, taper: float) -> float:
    """Size of tier `index` relative to the bottom tier (1.0 at the bottom, 1 - taper at the top)."""
    if count <= 1:
        return 1.0
    return 1.0 - taper * index / (count - 1)


def stacked_base(CF: CoordFrame, num_tiers: int = 2, taper: float = 0.3) -> List[Part]:
    """
    Description: A lamp base made of num_tiers flat boxes (round discs approximated by boxes)
        stacked from the bottom of the frame to its top. All tiers are equally tall and centred
        on the vertical axis of the frame. The lowest tier fills the frame's width and depth;
        the tiers above shrink linearly so that the top tier is (1 - taper) as wide and deep.
    Parts:
        tiers: lamp_base_part boxes, listed bottom to top.
        Valid options: [num_tiers]
    Parameters:
        num_tiers (int): number of stacked tiers, range [2, 4].
        taper (float): how much smaller the top tier is than the bottom one, as a fraction of the frame width and depth, range [0.0, 0.9].
    """
    tier_h = CF.height / num_tiers
    y0 = CF.y_pos - CF.height / 2
    return [
        make_part("lamp_base_part",
                  CF.width * _tier_scale(i, num_tiers, taper), tier_h, CF.depth * _tier_scale(i, num_tiers, taper),
                  CF.x_pos, y0 + (i + 0.5) * tier_h, CF.z_pos)
        for i in range(num_tiers)
    ]
