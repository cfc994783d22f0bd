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
    z_wall = CF.z_pos - CF.depth / 2
    z_plate_front = z_wall + CF.depth * plate_depth
    z_front = CF.z_pos + CF.depth / 2
    slot_w = CF.width / num_supports

    result = []
    result.append(make_part("surface_base", CF.width, CF.height, z_plate_front - z_wall,
                            CF.x_pos, CF.y_pos, (z_wall + z_plate_front) / 2))
    for k in range(num_supports):
        x_center = CF.x_pos - CF.width / 2 + slot_w * k + slot_w / 2
        result.append(make_part("horizontal_support", slot_w * support_size, CF.height * support_size,
                                z_front - z_plate_front, x_center, CF.y_pos, (z_plate_front + z_front) / 2))
    return result
