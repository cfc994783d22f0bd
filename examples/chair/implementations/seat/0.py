from typing import List


def seat(CF: CoordFrame, surface_thickness: float = 0.5, support_style: str = "apron",
         rail_width: float = 0.08) -> List[Part]:
    """
    Description: A seat: a flat seat surface (cushion or board) covering the top of the frame, carried by a support underneath that is either one slab, two side rails, or a four-rail apron around the edges.
    Parts:
        surface: one slab as wide and deep as the frame, in the top part of the frame.
        support: below the surface, one slab as wide and deep as the frame ("slab"), two rails along z flush with the left and right sides ("side_rails"), or front and back rails along x plus left and right rails between them ("apron").
        Valid options: [2, 3, 5]
    Parameters:
        surface_thickness (float): height of the seat surface as a fraction of the frame height, range [0.2, 0.8].
        support_style (str): construction under the surface, one of "slab", "side_rails", "apron".
        rail_width (float): width of the rails as a fraction of the frame width (side rails) or depth (front and back rails), range [0.03, 0.2].
    """
    st = surface_thickness * CF.height
    support_h = CF.height - st
    top = CF.y_pos + CF.height / 2
    bottom = CF.y_pos - CF.height / 2
    support_y = bottom + support_h / 2
    parts = [make_part("seat_surface", CF.width, st, CF.depth, CF.x_pos, top - st / 2, CF.z_pos)]

    if support_style == "slab":
        parts.append(make_part("seat_support", CF.width, support_h, CF.depth, CF.x_pos, support_y, CF.z_pos))
        return parts

    rw = rail_width * CF.width
    rd = rail_width * CF.depth
    if support_style == "side_rails":
        for side, sign in [("left", -1), ("right", 1)]:
            parts.append(make_part(f"seat_rail_{side}", rw, support_h, CF.depth,
                                   CF.x_pos + sign * (CF.width - rw) / 2, support_y, CF.z_pos))
        return parts

    # apron: front/back rails run the full width, side rails fit between them
    for end, sign in [("back", -1), ("front", 1)]:
        parts.append(make_part(f"apron_{end}", CF.width, support_h, rd, CF.x_pos, support_y,
                               CF.z_pos + sign * (CF.depth - rd) / 2))
    for side, sign in [("left", -1), ("right", 1)]:
        parts.append(make_part(f"apron_{side}", rw, support_h, CF.depth - 2 * rd,
                               CF.x_pos + sign * (CF.width - rw) / 2, support_y, CF.z_pos))
    return parts
