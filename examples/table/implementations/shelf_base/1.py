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
    leg_w = CF.width * leg_width
    leg_d = CF.depth * leg_depth
    thick = CF.height * shelf_thickness
    y_floor = CF.y_pos - CF.height / 2
    legs = [make_part("leg", leg_w, CF.height, leg_d, x, CF.y_pos, z)
            for x in (CF.x_pos - CF.width / 2 + leg_w / 2, CF.x_pos + CF.width / 2 - leg_w / 2)
            for z in (CF.z_pos - CF.depth / 2 + leg_d / 2, CF.z_pos + CF.depth / 2 - leg_d / 2)]
    lowest = y_floor + shelf_height * CF.height
    highest = y_floor + 0.8 * CF.height - thick
    bottoms = [lowest]
    if num_shelves > 1:
        gap = (highest - lowest) / (num_shelves - 1)
        bottoms = [lowest + k * gap for k in range(num_shelves)]
    shelves = [make_part("shelf", CF.width - 2 * leg_w, thick, CF.depth, CF.x_pos, b + thick / 2, CF.z_pos) for b in bottoms]
    return legs + shelves
