from typing import List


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
    # Each tier gets an equal share of the frame height.
    tier_height = CF.height / num_tiers
    bottom_y = CF.y_pos - CF.height / 2

    parts = []
    for i in range(num_tiers):
        # Linear shrink from the full frame size (bottom) to (1 - taper) (top).
        t = i / (num_tiers - 1)
        scale = 1.0 - taper * t
        tier_y = bottom_y + tier_height * i + tier_height / 2
        parts.append(make_part("lamp_base_part", CF.width * scale, tier_height, CF.depth * scale,
                               CF.x_pos, tier_y, CF.z_pos))
    return parts
