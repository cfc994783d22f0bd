from typing import List
import math


def _spoke_box(name: str, x_a: float, z_a: float, x_b: float, z_b: float, half_x: float, half_z: float,
               y0: float, y1: float) -> Part:
    lo_x = min(x_a, x_b) - half_x
    hi_x = max(x_a, x_b) + half_x
    lo_z = min(z_a, z_b) - half_z
    hi_z = max(z_a, z_b) + half_z
    return make_part(name, hi_x - lo_x, y1 - y0, hi_z - lo_z, (lo_x + hi_x) / 2, (y0 + y1) / 2, (lo_z + hi_z) / 2)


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
    if base_style not in ("star", "disc"):
        raise ValueError(f"base_style must be star or disc, not {base_style}")
    y0 = CF.y_pos - CF.height / 2
    y_leg = y0 + leg_height * CF.height
    y1 = CF.y_pos + CF.height / 2
    parts = []
    if base_style == "star":
        step = 2.0 * math.pi / num_legs
        unit = []
        for i in range(num_legs):
            unit.append((math.sin(i * step), math.cos(i * step)))
        # bounding box of the unit star, including the hub at the origin
        min_x = min([0.0] + [u[0] for u in unit])
        max_x = max([0.0] + [u[0] for u in unit])
        min_z = min([0.0] + [u[1] for u in unit])
        max_z = max([0.0] + [u[1] for u in unit])
        half_x = 0.5 * leg_width * CF.width
        half_z = 0.5 * leg_width * CF.depth
        left = CF.x_pos - CF.width / 2 + half_x
        back = CF.z_pos - CF.depth / 2 + half_z
        scale_x = (CF.width - 2 * half_x) / (max_x - min_x)
        scale_z = (CF.depth - 2 * half_z) / (max_z - min_z)
        hub = (left - min_x * scale_x, back - min_z * scale_z)
        for i, (ux, uz) in enumerate(unit):
            tip = (left + (ux - min_x) * scale_x, back + (uz - min_z) * scale_z)
            parts.append(_spoke_box(f"leg_{i}", hub[0], hub[1], tip[0], tip[1], half_x, half_z, y0, y_leg))
    else:
        hub = (CF.x_pos, CF.z_pos)
        parts.append(make_part("base_disc", CF.width, y_leg - y0, CF.depth, CF.x_pos, (y0 + y_leg) / 2, CF.z_pos))

    c = column_width * min(CF.width, CF.depth)
    if has_mount_plate:
        plate_bottom = y1 - 0.5 * leg_height * CF.height
        parts.append(make_part("column", c, plate_bottom - y_leg, c, hub[0], (plate_bottom + y_leg) / 2, hub[1]))
        parts.append(make_part("mount_plate", 2 * c, y1 - plate_bottom, 2 * c, hub[0], (plate_bottom + y1) / 2, hub[1]))
    else:
        parts.append(make_part("column", c, y1 - y_leg, c, hub[0], (y1 + y_leg) / 2, hub[1]))
    return parts
