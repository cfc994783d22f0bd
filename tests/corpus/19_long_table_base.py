# corpus: long table base with optional centre legs; BUG: raises IndexError when has_center_leg is True (1-based legs[4] off-by-one)
# expect: ok
from typing import List


def long_table_base(CF: CoordFrame, leg_size: float = 0.05, apron_height: float = 0.14,
                    has_center_leg: bool = False) -> List[Part]:
    """
    Description: A base for a long dining table: four corner legs with long aprons at the front
        and back and short aprons at the ends; very long tables get an extra pair of legs in the
        middle of the front and back aprons.
    Parts:
        legs: four corner legs, plus two centre legs when requested.
        aprons: front, back and two end aprons.
        Valid options: [8, 10]
    Parameters:
        leg_size (float): leg side as a fraction of the frame depth, range [0.03, 0.2].
        apron_height (float): apron height as a fraction of the frame height, range [0.05, 0.3].
        has_center_leg (bool): adds a leg in the middle of the front and back aprons.
    """
    s = CF.depth * leg_size
    ah = CF.height * apron_height
    t = s * 0.4
    legs = []
    # order: back-left, front-left, back-right, front-right
    for sx in (-1, 1):
        for sz in (-1, 1):
            legs.append(make_part("leg", s, CF.height, s, CF.x_pos + sx * (CF.width - s) / 2, CF.y_pos,
                                  CF.z_pos + sz * (CF.depth - s) / 2))
    y = CF.y_pos + CF.height / 2 - ah / 2
    aprons = [
        make_part("front_apron", CF.width - 2 * s, ah, t, CF.x_pos, y, CF.z_pos + (CF.depth - t) / 2),
        make_part("back_apron", CF.width - 2 * s, ah, t, CF.x_pos, y, CF.z_pos - (CF.depth - t) / 2),
        make_part("left_apron", t, ah, CF.depth - 2 * s, CF.x_pos - (CF.width - t) / 2, y, CF.z_pos),
        make_part("right_apron", t, ah, CF.depth - 2 * s, CF.x_pos + (CF.width - t) / 2, y, CF.z_pos),
    ]
    if has_center_leg:
        # midway between the front legs (the 2nd and the 4th leg)
        mid_x = (legs[2].x_pos + legs[4].x_pos) / 2
        for z in (legs[1].z_pos, legs[0].z_pos):
            legs.append(make_part("center_leg", s, CF.height - ah, s, mid_x, CF.y_pos - ah / 2, z))
    return legs + aprons
