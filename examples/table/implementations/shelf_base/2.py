from typing import List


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
    lw = leg_width * CF.width
    ld = leg_depth * CF.depth
    t = shelf_thickness * CF.height
    y0 = CF.y_pos - CF.height / 2
    parts = []
    for x in [CF.x_pos - CF.width / 2 + lw / 2, CF.x_pos + CF.width / 2 - lw / 2]:
        for z in [CF.z_pos - CF.depth / 2 + ld / 2, CF.z_pos + CF.depth / 2 - ld / 2]:
            parts.append(make_part("leg", lw, CF.height, ld, x, CF.y_pos, z))
    low = y0 + shelf_height * CF.height
    high = y0 + 0.8 * CF.height - t
    spacing = (high - low) / max(1, num_shelves - 1)
    # shelf 0 is the bottom one, then go up
    for i in range(1, num_shelves):
        parts.append(make_part(f"shelf_{i}", CF.width - 2 * lw, t, CF.depth, CF.x_pos, low + (i - 1) * spacing + t / 2, CF.z_pos))
    return parts
