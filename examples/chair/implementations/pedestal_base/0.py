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
    lw_x = leg_width * CF.width
    lw_z = leg_width * CF.depth
    lh = leg_height * CF.height
    bottom = CF.y_pos - CF.height / 2
    top = CF.y_pos + CF.height / 2
    parts = []

    if base_style == "disc":
        hub_x = CF.x_pos
        hub_z = CF.z_pos
        parts.append(make_part("foot_disc", CF.width, lh, CF.depth, CF.x_pos, bottom + lh / 2, CF.z_pos))
    else:
        # unit directions of the spokes; leg 0 points to the front (+z)
        dirs = [(math.sin(2 * math.pi * i / num_legs), math.cos(2 * math.pi * i / num_legs)) for i in range(num_legs)]
        ux_min = min(0.0, min(d[0] for d in dirs))
        ux_max = max(0.0, max(d[0] for d in dirs))
        uz_min = min(0.0, min(d[1] for d in dirs))
        uz_max = max(0.0, max(d[1] for d in dirs))

        def to_x(u: float) -> float:
            return CF.x_pos - CF.width / 2 + lw_x / 2 + (u - ux_min) / (ux_max - ux_min) * (CF.width - lw_x)

        def to_z(u: float) -> float:
            return CF.z_pos - CF.depth / 2 + lw_z / 2 + (u - uz_min) / (uz_max - uz_min) * (CF.depth - lw_z)

        hub_x = to_x(0.0)
        hub_z = to_z(0.0)
        for i, (ux, uz) in enumerate(dirs):
            tip_x = to_x(ux)
            tip_z = to_z(uz)
            width = abs(tip_x - hub_x) + lw_x
            depth = abs(tip_z - hub_z) + lw_z
            parts.append(make_part(f"leg_{i}", width, lh, depth, (tip_x + hub_x) / 2, bottom + lh / 2, (tip_z + hub_z) / 2))

    side = column_width * min(CF.width, CF.depth)
    plate_h = 0.5 * lh if has_mount_plate else 0.0
    col_h = CF.height - lh - plate_h
    parts.append(make_part("column", side, col_h, side, hub_x, bottom + lh + col_h / 2, hub_z))
    if has_mount_plate:
        parts.append(make_part("mount_plate", 2 * side, plate_h, 2 * side, hub_x, top - plate_h / 2, hub_z))
    return parts
