# corpus: swivel office-chair base with n star arms placed by math.radians/cos/sin and normalised with min/max over generator expressions
# expect: ok
from typing import List
import math

CASTER_HEIGHTS = {"wheels": 0.18, "glides": 0.07}


def swivel_base(CF: CoordFrame, num_arms: int = 5, column_width: float = 0.12,
                hub_height: float = 0.12, caster_style: str = "wheels") -> List[Part]:
    """
    Description: A swivel pedestal base: a gas column rising from a central hub, with a star of
        arms that end in casters on the floor. The star is stretched so that the casters touch
        every side of the frame.
    Parts:
        column: the vertical gas column up to the seat.
        hub: the block the arms radiate from.
        arms: one block per arm, the box around the arm.
        casters: one caster (or glide) at the end of each arm.
        Valid options: [2 * num_arms + 2]
    Parameters:
        num_arms (int): number of star arms, range [3, 6].
        column_width (float): column side as a fraction of the frame width, range [0.05, 0.25].
        hub_height (float): hub height as a fraction of the frame height, range [0.05, 0.25].
        caster_style (str): what the arms end in, one of "wheels", "glides".
    """
    if num_arms < 3:
        raise ValueError("a swivel base needs at least three arms")
    floor = CF.y_pos - CF.height / 2
    caster_h = CF.height * CASTER_HEIGHTS[caster_style]
    caster = min(CF.width, CF.depth) * 0.1
    hub_h = CF.height * hub_height
    hub_w = max(CF.width * column_width * 1.5, caster)
    col_w = CF.width * column_width
    col_h = CF.height - caster_h - hub_h

    angles = [math.radians(90 + 360 * k / num_arms) for k in range(num_arms)]
    cos_max = max(abs(math.cos(a)) for a in angles)
    s_lo = min(math.sin(a) for a in angles)
    s_hi = max(math.sin(a) for a in angles)

    parts = [
        make_part("column", col_w, col_h, col_w, CF.x_pos, floor + caster_h + hub_h + col_h / 2, CF.z_pos),
        make_part("hub", hub_w, hub_h, hub_w, CF.x_pos, floor + caster_h + hub_h / 2, CF.z_pos),
    ]
    hub_z = CF.z_pos
    for k, a in enumerate(angles):
        u = math.cos(a) / cos_max
        v = (math.sin(a) - s_lo) / (s_hi - s_lo)
        x = CF.x_pos + u * (CF.width / 2 - caster / 2)
        z = CF.z_pos - CF.depth / 2 + caster / 2 + v * (CF.depth - caster)
        # the arm is shown as the box around the segment from the hub to the caster
        arm_w = abs(x - CF.x_pos) + caster
        arm_d = abs(z - hub_z) + caster
        parts.append(make_part(f"arm_{k}", arm_w, hub_h * 0.6, arm_d, (x + CF.x_pos) / 2,
                               floor + caster_h + hub_h * 0.3, (z + hub_z) / 2))
        parts.append(make_part(f"caster_{k}", caster, caster_h, caster, x, floor + caster_h / 2, z))
    return parts
