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
    surf_h = surface_thickness * CF.height
    frame_h = CF.height - surf_h
    y_frame = CF.y_pos - CF.height / 2 + frame_h / 2
    parts = [make_part("seat_surface", CF.width, surf_h, CF.depth, CF.x_pos, CF.y_pos + CF.height / 2 - surf_h / 2, CF.z_pos)]
    rw = rail_width * CF.width
    rd = rail_width * CF.depth
    if support_style == "slab":
        parts.append(make_part("seat_support", CF.width, frame_h, CF.depth, CF.x_pos, y_frame, CF.z_pos))
    elif support_style == "side_rails":
        parts.append(make_part("rail_left", rw, frame_h, CF.depth, CF.x_pos - CF.width / 2 + rw / 2, y_frame, CF.z_pos))
        parts.append(make_part("rail_right", rw, frame_h, CF.depth, CF.x_pos + CF.width / 2 - rw / 2, y_frame, CF.z_pos))
    else:
        # apron rails around the edge: front, left and right
        parts.append(make_part("apron_front", CF.width, frame_h, rd, CF.x_pos, y_frame, CF.z_pos + CF.depth / 2 - rd / 2))
        for x in [CF.x_pos - CF.width / 2 + rw / 2, CF.x_pos + CF.width / 2 - rw / 2]:
            parts.append(make_part("apron_side", rw, frame_h, CF.depth - rd, x, y_frame, CF.z_pos - rd / 2))
    return parts
