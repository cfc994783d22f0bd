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
    # typical pedestal table: 75 cm tall, 60 cm round foot
    height = 0.75
    foot = 0.6
    fh = foot_height * height
    y_floor = -height / 2
    parts = []
    if foot_style == "slab":
        parts.append(make_part("foot", foot, fh, foot, 0.0, y_floor + fh / 2, 0.0))
    else:
        parts.append(make_part("foot_x", foot, fh, column_width * foot, 0.0, y_floor + fh / 2, 0.0))
        parts.append(make_part("foot_z", column_width * foot, fh, foot, 0.0, y_floor + fh / 2, 0.0))
    col_h = height - fh - (fh if has_top_plate else 0.0)
    parts.append(make_part("column", column_width * foot, col_h, column_width * foot, 0.0, y_floor + fh + col_h / 2, 0.0))
    if has_top_plate:
        parts.append(make_part("plate", plate_width * foot, fh, plate_width * foot, 0.0, height / 2 - fh / 2, 0.0))
    return parts
