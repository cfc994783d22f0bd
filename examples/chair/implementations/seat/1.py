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
    thick = CF.height * surface_thickness
    under = CF.height - thick
    y_under = CF.y_pos - CF.height / 2 + under / 2
    surface = make_part("seat_surface", CF.width, thick, CF.depth, CF.x_pos, CF.y_pos + CF.height / 2 - thick / 2, CF.z_pos)
    rail_x = CF.width * rail_width
    rail_z = CF.depth * rail_width
    supports = []
    if support_style == "slab":
        supports = [make_part("seat_support", CF.width, under, CF.depth, CF.x_pos, y_under, CF.z_pos)]
    elif support_style == "side_rails":
        supports = [make_part("seat_frame", rail_x, under, CF.depth, CF.x_pos + s * (CF.width - rail_x) / 2, y_under, CF.z_pos)
                    for s in (-1, 1)]
    elif support_style == "apron":
        supports = [make_part("seat_frame", CF.width, under, rail_z, CF.x_pos, y_under, CF.z_pos + s * (CF.depth - rail_z) / 2)
                    for s in (-1, 1)]
        supports += [make_part("seat_frame", rail_x, under, CF.depth - 2 * rail_z, CF.x_pos + s * (CF.width - rail_x) / 2,
                               y_under, CF.z_pos) for s in (-1, 1)]
    else:
        raise ValueError(f"unknown support_style: {support_style}")
    return [surface] + supports
