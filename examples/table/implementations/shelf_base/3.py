from typing import List


def _block(name: str, x0: float, x1: float, y0: float, y1: float, z0: float, z1: float) -> Part:
    return make_part(name, x1 - x0, y1 - y0, z1 - z0, (x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2)


def shelf_base(CF: CoordFrame, leg_width: float = 0.06, leg_depth: float = 0.06,
               num_shelves: int = 1, shelf_height: float = 0.15,
               shelf_thickness: float = 0.05) -> List[Part]:
    """
    Description: Four full-height corner legs joined by one or more lower shelf panels that span between the legs, as on side tables, console tables and TV stands.
    Parts:
        legs: four vertical legs, one in each corner of the frame, flush with its sides.
        shelves: num_shelves flat panels between the inner faces of the left and right legs, as deep as the frame; the lowest starts at shelf_height and any further shelves are evenly spaced up to 80% of the frame height.
        Valid options: [4 + num_shelves]
    Parameters:
        leg_width (float): leg size along x as a fraction of the frame width, range [0.02, 0.2].
        leg_depth (float): leg size along z as a fraction of the frame depth, range [0.02, 0.3].
        num_shelves (int): number of shelf panels, range [1, 3].
        shelf_height (float): height of the underside of the lowest shelf above the bottom of the frame as a fraction of the frame height, range [0.0, 0.4].
        shelf_thickness (float): thickness of each shelf as a fraction of the frame height, range [0.02, 0.1].
    """
    x0, x1 = CF.x_pos - CF.width / 2, CF.x_pos + CF.width / 2
    y0, y1 = CF.y_pos - CF.height / 2, CF.y_pos + CF.height / 2
    z0, z1 = CF.z_pos - CF.depth / 2, CF.z_pos + CF.depth / 2
    lw, ld = leg_width * CF.width, leg_depth * CF.depth
    parts = [_block("leg_bl", x0, x0 + lw, y0, y1, z0, z0 + ld), _block("leg_br", x1 - lw, x1, y0, y1, z0, z0 + ld),
             _block("leg_fl", x0, x0 + lw, y0, y1, z1 - ld, z1), _block("leg_fr", x1 - lw, x1, y0, y1, z1 - ld, z1)]
    t = shelf_thickness * CF.height
    a = y0 + shelf_height * CF.height
    b = y0 + 0.8 * CF.height - t
    for i in range(num_shelves):
        frac = 0.0 if num_shelves == 1 else i / (num_shelves - 1)
        s = a + frac * (b - a)
        parts.append(_block(f"shelf_{i}", x0 + lw, x1 - lw, s, s + t, z0, z1))
    return parts
