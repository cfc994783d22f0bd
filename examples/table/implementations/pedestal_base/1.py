from typing import List


def pedestal_base(CF: CoordFrame, foot_style: str = "slab", foot_height: float = 0.08,
                  column_width: float = 0.25, has_top_plate: bool = True,
                  plate_width: float = 0.6) -> List[Part]:
    """
    Description: A pedestal base: one central column standing on a floor foot that spans the whole frame, with an optional flat plate on top of the column that carries the table top.
    Parts:
        foot: on the bottom of the frame, either one slab as wide and deep as the frame ("slab") or two crossing bars, one along x and one along z, each spanning the frame ("cross").
        column: one vertical column centred in the frame, from the top of the foot up to the plate (or the top of the frame).
        plate: an optional flat plate centred on the column, flush with the top of the frame, as thick as the foot.
        Valid options: [(1 if foot_style == "slab" else 2) + 1 + (1 if has_top_plate else 0)]
    Parameters:
        foot_style (str): shape of the foot, one of "slab", "cross".
        foot_height (float): thickness of the foot and of the plate as a fraction of the frame height, range [0.02, 0.2].
        column_width (float): column width and depth as fractions of the frame width and depth (also the width of the cross bars), range [0.05, 0.5].
        has_top_plate (bool): adds the plate on top of the column.
        plate_width (float): plate width and depth as fractions of the frame width and depth, range [0.1, 1.0].
    """
    if foot_style not in ["slab", "cross"]:
        raise ValueError("foot_style must be 'slab' or 'cross'")
    t = CF.height * foot_height
    y_floor = CF.y_pos - CF.height / 2
    y_ceiling = CF.y_pos + CF.height / 2
    foot_y = y_floor + t / 2

    feet = [make_part("pedestal", CF.width, t, CF.depth, CF.x_pos, foot_y, CF.z_pos)] if foot_style == "slab" else [
        make_part("pedestal_bar", CF.width, t, CF.depth * column_width, CF.x_pos, foot_y, CF.z_pos),
        make_part("pedestal_bar", CF.width * column_width, t, CF.depth, CF.x_pos, foot_y, CF.z_pos),
    ]
    plate_t = t if has_top_plate else 0.0
    col_h = CF.height - t - plate_t
    column = make_part("column", CF.width * column_width, col_h, CF.depth * column_width, CF.x_pos,
                       y_floor + t + col_h / 2, CF.z_pos)
    plate = []
    if has_top_plate:
        plate = [make_part("plate", CF.width * plate_width, plate_t, CF.depth * plate_width, CF.x_pos,
                           y_ceiling - plate_t / 2, CF.z_pos)]
    return feet + [column] + plate
