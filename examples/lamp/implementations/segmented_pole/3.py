from typing import List


def segmented_pole(CF: CoordFrame, num_segments: int = 2, segment_width: float = 0.5,
                   collar_height: float = 0.04) -> List[Part]:
    """
    Description: A vertical lamp pole as tall as the frame, made of num_segments equal rods
        joined end to end by short collars. The collars fill the frame's width and depth; the
        rods are thinner (segment_width of the frame's width and depth) and all parts are
        centred on the frame's vertical axis. The lowest rod stands on the bottom of the frame
        and the highest rod reaches its top.
    Parts:
        rods: num_segments lamp_pole boxes, bottom to top.
        collars: num_segments - 1 lamp_pole boxes, one between each pair of consecutive rods.
        Valid options: [2 * num_segments - 1]
    Parameters:
        num_segments (int): number of rods in the pole, range [2, 5].
        segment_width (float): rod width and depth as a fraction of the frame width and depth, range [0.2, 1.0].
        collar_height (float): height of each collar as a fraction of the frame height, range [0.01, 0.15].
    """
    num_collars = num_segments - 1
    collar_h = CF.height * collar_height
    rod_h = (CF.height - num_collars * collar_h) / num_segments
    pitch = rod_h + collar_h
    bottom = CF.y_pos - CF.height / 2

    rods = [make_part("lamp_pole", CF.width * segment_width, rod_h, CF.depth * segment_width,
                      CF.x_pos, bottom + i * pitch + rod_h / 2, CF.z_pos) for i in range(num_segments)]
    collars = [make_part("lamp_pole", CF.width, collar_h, CF.depth,
                         CF.x_pos, bottom + i * pitch + rod_h + collar_h / 2, CF.z_pos) for i in range(num_collars)]
    return rods + collars
