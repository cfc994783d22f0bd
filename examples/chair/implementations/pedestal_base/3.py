from typing import List
import math


def pedestal_base(CF: CoordFrame, base_style: str = "star", num_legs: int = 5,
                  column_width: float = 0.12, leg_height: float = 0.15, leg_width: float = 0.08,
                  has_mount_plate: bool = True) -> List[Part]:
    """
    Description: A swivel (office chair) base: a central gas-lift column standing on a floor base that spans the frame, either a star of radial legs or one flat disc, with an optional mounting plate under the seat; each radial leg is approximated by the axis-aligned box spanning from the hub to its tip.
    Parts:
        base: on the bottom of the frame, either num_legs flat radial legs evenly spaced in angle starting with one pointing to the front (+z), their tips together reaching every side of the frame ("star"), or one flat slab as wide and deep as the frame ("disc").
        column: one vertical column at the hub (the centre of the frame for a disc), from the top of the base up to the plate (or the top of the frame).
        plate: an optional flat square plate on top of the column, flush with the top of the frame.
        Valid options: [(num_legs if base_style == "star" else 1) + 1 + (1 if has_mount_plate else 0)]
    Parameters:
        base_style (str): kind of floor base, one of "star", "disc".
        num_legs (int): number of radial legs of a star base, range [3, 6].
        column_width (float): side of the square column as a fraction of the smaller of frame width and depth, range [0.05, 0.3].
        leg_height (float): thickness of the legs or disc as a fraction of the frame height, range [0.05, 0.3].
        leg_width (float): width of each radial leg across its direction, as a fraction of the frame width (along x) and depth (along z), range [0.03, 0.2].
        has_mount_plate (bool): adds the plate under the seat, twice as wide as the column and half as thick as the base.
    """
    radius_x = CF.width / 2
    radius_z = CF.depth / 2
    lh = leg_height * CF.height
    leg_w = leg_width * min(CF.width, CF.depth)
    y_leg = CF.y_pos - CF.height / 2 + lh / 2
    parts = []
    if base_style == "disc":
        parts.append(make_part("disc", CF.width, lh, CF.depth, CF.x_pos, y_leg, CF.z_pos))
    else:
        for i in range(num_legs):
            angle = 2 * math.pi * i / num_legs
            tip_x = CF.x_pos + radius_x * math.sin(angle)
            tip_z = CF.z_pos + radius_z * math.cos(angle)
            parts.append(make_part(f"leg_{i}", abs(tip_x - CF.x_pos) + leg_w, lh, abs(tip_z - CF.z_pos) + leg_w,
                                   (tip_x + CF.x_pos) / 2, y_leg, (tip_z + CF.z_pos) / 2))
    col = column_width * min(CF.width, CF.depth)
    plate_h = lh / 2 if has_mount_plate else 0.0
    col_h = CF.height - lh - plate_h
    parts.append(make_part("column", col, col_h, col, CF.x_pos, CF.y_pos - CF.height / 2 + lh + col_h / 2, CF.z_pos))
    if has_mount_plate:
        parts.append(make_part("plate", 2 * col, plate_h, 2 * col, CF.x_pos, CF.y_pos + CF.height / 2 - plate_h / 2, CF.z_pos))
    return parts
