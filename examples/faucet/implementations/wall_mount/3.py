from typing import List


def wall_mount(CF: CoordFrame, num_supports: int = 2, plate_depth: float = 0.2,
               support_size: float = 0.4) -> List[Part]:
    """
    Description: The wall fixing of a wall-mounted faucet: a back plate against the wall that
        fills the frame's width and height at the back of the frame, and num_supports horizontal
        supports (the inlet pipes) sticking out of the plate to the front of the frame. The width
        is split into num_supports equal slots; each support is centred in its slot and at
        mid-height, support_size of its slot wide and support_size of the frame tall.
    Parts:
        plate: one surface_base box.
        supports: num_supports horizontal_support boxes, left to right.
        Valid options: [num_supports + 1]
    Parameters:
        num_supports (int): number of horizontal supports, range [1, 4].
        plate_depth (float): plate thickness as a fraction of the frame depth, range [0.05, 0.9].
        support_size (float): support width (of its slot) and height (of the frame) as a fraction, range [0.1, 1.0].
    """
    plate_d = CF.depth * plate_depth
    sup_d = CF.depth - plate_d
    # plate against the wall, supports coming out of it
    plate_z = CF.z_pos + CF.depth / 2 - plate_d / 2
    sup_z = plate_z - plate_d / 2 - sup_d / 2
    slot = CF.width / num_supports
    parts = [make_part("surface_base", CF.width, CF.height, plate_d, CF.x_pos, CF.y_pos, plate_z)]
    for i in range(num_supports):
        parts.append(make_part("horizontal_support", slot * support_size, CF.height * support_size, sup_d,
                               CF.x_pos - CF.width / 2 + slot * (i + 0.5), CF.y_pos, sup_z))
    return parts
