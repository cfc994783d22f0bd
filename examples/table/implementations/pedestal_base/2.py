from typing import List


def _centred(name: str, CF: CoordFrame, w: float, d: float, y0: float, y1: float) -> Part:
    return make_part(name, w, y1 - y0, d, CF.x_pos, (y0 + y1) / 2, CF.z_pos)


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
    y_levels = [CF.y_pos - CF.height / 2, CF.y_pos - CF.height / 2 + foot_height * CF.height]
    y_top = CF.y_pos + CF.height / 2
    plate_bottom = y_top - foot_height * CF.height
    parts = []
    if foot_style == "cross":
        parts.append(_centred("foot_bar_x", CF, CF.width, column_width * CF.depth, y_levels[0], y_levels[1]))
        parts.append(_centred("foot_bar_z", CF, column_width * CF.width, CF.depth, y_levels[0], y_levels[1]))
    else:
        parts.append(_centred("foot", CF, CF.width, CF.depth, y_levels[0], y_levels[1]))
    parts.append(_centred("column", CF, column_width * CF.width, column_width * CF.depth, y_levels[1],
                          plate_bottom if has_top_plate else y_top))
    if has_top_plate:
        parts.append(_centred("top_plate", CF, plate_width * CF.width, plate_width * CF.depth, plate_bottom, y_top))
    return parts
