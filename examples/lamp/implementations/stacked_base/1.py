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
    parts = []
    top_y = CF.y_pos + CF.height / 2
    h = CF.height / num_tiers

    for i in range(num_tiers):
        scale = 1.0 - taper * i / (num_tiers - 1)
        w = CF.width * scale
        d = CF.depth * scale
        # stack the tiers, first tier is the widest one
        y = top_y - (i + 0.5) * h
        parts.append(make_part("lamp_base_part", w, h, d, CF.x_pos, y, CF.z_pos))

    return parts
