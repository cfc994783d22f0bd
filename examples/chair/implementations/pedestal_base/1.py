from typing import List
import math


# Spoke angles (degrees, 0 = front) of a classic five-star office chair base.
STAR_ANGLES = [0.0, 72.0, 144.0, 216.0, 288.0]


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
    leg_t = CF.height * leg_height
    y_floor = CF.y_pos - CF.height / 2
    result = []
    if base_style == "disc":
        hub_x, hub_z = CF.x_pos, CF.z_pos
        result.append(make_part("pedestal", CF.width, leg_t, CF.depth, CF.x_pos, y_floor + leg_t / 2, CF.z_pos))
    else:
        angles = [math.radians(STAR_ANGLES[i]) for i in range(num_legs)]
        xs = [math.sin(a) for a in angles]
        zs = [math.cos(a) for a in angles]
        x_lo, x_hi = min(xs + [0.0]), max(xs + [0.0])
        z_lo, z_hi = min(zs + [0.0]), max(zs + [0.0])
        leg_wx = CF.width * leg_width
        leg_wz = CF.depth * leg_width
        sx = (CF.width - leg_wx) / (x_hi - x_lo)
        sz = (CF.depth - leg_wz) / (z_hi - z_lo)
        x_start = CF.x_pos - CF.width / 2 + leg_wx / 2
        z_start = CF.z_pos - CF.depth / 2 + leg_wz / 2
        hub_x = x_start + (0.0 - x_lo) * sx
        hub_z = z_start + (0.0 - z_lo) * sz
        for n, (ux, uz) in enumerate(zip(xs, zs)):
            tx = x_start + (ux - x_lo) * sx
            tz = z_start + (uz - z_lo) * sz
            result.append(make_part(f"star_leg_{n}", abs(tx - hub_x) + leg_wx, leg_t, abs(tz - hub_z) + leg_wz,
                                    (tx + hub_x) / 2, y_floor + leg_t / 2, (tz + hub_z) / 2))
    col = column_width * min(CF.width, CF.depth)
    plate_t = leg_t / 2 if has_mount_plate else 0.0
    column_h = CF.height - leg_t - plate_t
    result.append(make_part("gas_lift", col, column_h, col, hub_x, y_floor + leg_t + column_h / 2, hub_z))
    if has_mount_plate:
        result.append(make_part("plate", 2 * col, plate_t, 2 * col, hub_x, CF.y_pos + CF.height / 2 - plate_t / 2, hub_z))
    return result
