from typing import List
import math


def _arm_direction(i: int, n: int) -> List[float]:
    """[x, z] unit direction of arm i of n; arm 0 points to the front."""
    a = 2.0 * math.pi * i / n
    return [math.sin(a), math.cos(a)]


def _remap(lo: float, hi: float, out_lo: float, out_hi: float) -> List[float]:
    """[out_lo, lo, scale] so that out_lo + (v - lo) * scale maps [lo, hi] onto [out_lo, out_hi]."""
    return [out_lo, lo, (out_hi - out_lo) / (hi - lo)]


def chandelier_arms(CF: CoordFrame, num_arms: int = 4, hub_width: float = 0.15,
                    arm_height: float = 0.1, bulb_width: float = 0.15) -> List[Part]:
    """
    Description: The body of a chandelier or candelabra: a central hub column as tall as the
        frame, num_arms horizontal arms at the bottom of the frame radiating from the hub at
        equal angles (the first pointing to the front), and one upright bulb standing on the tip
        of each arm and reaching the top of the frame. The tips lie on an ellipse stretched so
        that the outermost bulbs touch the sides of the frame; each arm is the axis-aligned box
        around the segment from the hub to its tip, half a bulb thick.
    Parts:
        hub: one lamp_pole box.
        arms: num_arms lamp_arm boxes.
        bulbs: num_arms light_bulb boxes, one on each arm tip.
        Valid options: [2 * num_arms + 1]
    Parameters:
        num_arms (int): number of arms, range [3, 8].
        hub_width (float): hub width and depth as a fraction of the frame width and depth, range [0.05, 0.4].
        arm_height (float): arm thickness as a fraction of the frame height, range [0.05, 0.5].
        bulb_width (float): bulb width and depth as a fraction of the frame width and depth, range [0.05, 0.3].
    """
    y0 = CF.y_pos - CF.height / 2
    bw = bulb_width * CF.width
    bd = bulb_width * CF.depth
    arm_h = arm_height * CF.height

    dirs = [_arm_direction(i, num_arms) for i in range(num_arms)]
    us = [u for u, v in dirs]
    vs = [v for u, v in dirs]
    x_of = _remap(min(us), max(us), CF.x_pos - CF.width / 2 + bw / 2, CF.x_pos + CF.width / 2 - bw / 2)
    z_of = _remap(min(vs), max(vs), CF.z_pos - CF.depth / 2 + bd / 2, CF.z_pos + CF.depth / 2 - bd / 2)
    hx = x_of[0] + (0.0 - x_of[1]) * x_of[2]
    hz = z_of[0] + (0.0 - z_of[1]) * z_of[2]

    out = [make_part("lamp_pole", hub_width * CF.width, CF.height, hub_width * CF.depth, hx, CF.y_pos, hz)]
    bulbs = []
    for u, v in dirs:
        tx = x_of[0] + (u - x_of[1]) * x_of[2]
        tz = z_of[0] + (v - z_of[1]) * z_of[2]
        lo_x = min(hx, tx) - bw / 4
        hi_x = max(hx, tx) + bw / 4
        lo_z = min(hz, tz) - bd / 4
        hi_z = max(hz, tz) + bd / 4
        out.append(make_part("lamp_arm", hi_x - lo_x, arm_h, hi_z - lo_z, (lo_x + hi_x) / 2, y0 + arm_h / 2, (lo_z + hi_z) / 2))
        bulbs.append(make_part("light_bulb", bw, CF.height - arm_h, bd, tx, y0 + arm_h + (CF.height - arm_h) / 2, tz))
    return out + bulbs
