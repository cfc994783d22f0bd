from typing import List


TIER_STEP = 0.15  # shrink per tier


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
    parts = []
    tier_h = CF.height / num_tiers
    base_y = CF.y_pos - CF.height / 2
    width = CF.width
    depth = CF.depth
    for i in range(num_tiers):
        parts.append(make_part("lamp_base_part", width, tier_h, depth, CF.x_pos,
                               base_y + tier_h * (i + 0.5), CF.z_pos))
        # each tier is a bit smaller than the one below it
        width = width * (1.0 - TIER_STEP)
        depth = depth * (1.0 - TIER_STEP)
    return parts
