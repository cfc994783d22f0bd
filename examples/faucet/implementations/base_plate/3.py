from typing import List


def base_plate(CF: CoordFrame, num_mounts: int = 1, plate_height: float = 0.4,
               mount_width: float = 0.6, mount_depth: float = 0.5) -> List[Part]:
    """
    Description: The deck part of a faucet: a flat plate filling the bottom plate_height of the
        frame over its full width and depth, with num_mounts mounting collars standing on it and
        reaching the top of the frame. The width of the frame is split into num_mounts equal
        slots and each collar is centred in its slot (and in depth); a collar is mount_width of
        its slot wide and mount_depth of the frame deep. Spouts and handles sit on the collars.
    Parts:
        plate: one surface_base box.
        mounts: num_mounts surface_base boxes, left to right.
        Valid options: [num_mounts + 1]
    Parameters:
        num_mounts (int): number of mounting collars, range [1, 4].
        plate_height (float): plate thickness as a fraction of the frame height, range [0.1, 0.9].
        mount_width (float): collar width as a fraction of its slot width, range [0.1, 1.0].
        mount_depth (float): collar depth as a fraction of the frame depth, range [0.1, 1.0].
    """
    slot = CF.width / num_mounts
    plate_top = CF.y_pos - CF.height / 2 + CF.height * plate_height
    collar_h = CF.y_pos + CF.height / 2 - plate_top
    xs = [CF.x_pos - CF.width / 2 + slot / 2 + i * slot for i in range(num_mounts)]
    parts = [make_part("surface_base", CF.width, CF.height * plate_height, CF.depth,
                       CF.x_pos, plate_top - CF.height * plate_height / 2, CF.z_pos)]
    parts.extend([make_part("surface_base", slot * mount_width, collar_h, CF.depth * mount_depth,
                            x, plate_top + collar_h / 2, CF.z_pos) for x in xs])
    return parts
