from typing import List


def _slab(name: str, lo: List[float], hi: List[float]) -> Part:
    size = [h - l for l, h in zip(lo, hi)]
    centre = [(l + h) / 2 for l, h in zip(lo, hi)]
    return make_part(name, size[0], size[1], size[2], centre[0], centre[1], centre[2])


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
    lo = [CF.x_pos - CF.width / 2, CF.y_pos - CF.height / 2, CF.z_pos - CF.depth / 2]
    hi = [CF.x_pos + CF.width / 2, CF.y_pos + CF.height / 2, CF.z_pos + CF.depth / 2]
    split_y = hi[1] - surface_thickness * CF.height
    parts = [_slab("seat_surface", [lo[0], split_y, lo[2]], hi)]
    rw = rail_width * CF.width
    rd = rail_width * CF.depth
    if support_style == "slab":
        parts.append(_slab("seat_support", lo, [hi[0], split_y, hi[2]]))
    elif support_style == "side_rails":
        parts.append(_slab("seat_rail_left", lo, [lo[0] + rw, split_y, hi[2]]))
        parts.append(_slab("seat_rail_right", [hi[0] - rw, lo[1], lo[2]], [hi[0], split_y, hi[2]]))
    elif support_style == "apron":
        parts.append(_slab("apron_back", lo, [hi[0], split_y, lo[2] + rd]))
        parts.append(_slab("apron_front", [lo[0], lo[1], hi[2] - rd], [hi[0], split_y, hi[2]]))
        parts.append(_slab("apron_left", [lo[0], lo[1], lo[2] + rd], [lo[0] + rw, split_y, hi[2] - rd]))
        parts.append(_slab("apron_right", [hi[0] - rw, lo[1], lo[2] + rd], [hi[0], split_y, hi[2] - rd]))
    else:
        raise ValueError("support_style must be one of slab, side_rails, apron")
    return parts
