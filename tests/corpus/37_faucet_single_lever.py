# corpus: single-lever faucet: spout style branches with a gooseneck made of riser + arch + drop, lever angle via math.sin/cos, .startswith() checks, tuple of sizes unpacked
# expect: ok
from typing import List
import math


def single_lever_faucet(CF: CoordFrame, spout_style: str = "straight", body_width: float = 0.25,
                        spout_height: float = 0.45, lever_angle: float = 30.0,
                        plate_height: float = 0.06) -> List[Part]:
    """
    Description: A single-lever basin mixer: a round escutcheon plate on the basin, a body
        column at the back of the frame, a spout running forward to a nozzle at the front, and
        a lever on top of the body tilted back by lever_angle.
    Parts:
        plate: the escutcheon on the basin.
        body: the mixer body.
        spout: the spout pieces (two for a straight spout, three for a gooseneck).
        lever: the lever handle.
        Valid options: [5, 6]
    Parameters:
        spout_style (str): spout shape, one of "straight", "gooseneck".
        body_width (float): body width as a fraction of the frame width (at most 0.3 of the depth), range [0.15, 0.6].
        spout_height (float): height of the spout above the plate as a fraction of the frame height, range [0.2, 0.7].
        lever_angle (float): lever tilt from vertical in degrees, range [0.0, 60.0].
        plate_height (float): plate height as a fraction of the frame height, range [0.02, 0.1].
    """
    floor = CF.y_pos - CF.height / 2
    top = CF.y_pos + CF.height / 2
    back = CF.z_pos - CF.depth / 2
    front = CF.z_pos + CF.depth / 2
    bw = min(CF.width * body_width, CF.depth * 0.3)
    ph = CF.height * plate_height
    plate_d = min(bw * 1.4, CF.depth)
    plate_w = CF.width * 0.6
    # the lever sits on the body and leans back: its box grows with the angle
    lever_len = CF.height * 0.25
    a = math.radians(lever_angle)
    lever_h = lever_len * math.cos(a) + 0.01
    lever_d = max(bw * 0.3, lever_len * math.sin(a))
    body_h = CF.height - ph - lever_h
    bz = back + plate_d / 2
    parts = [
        make_part("plate", plate_w, ph, plate_d, CF.x_pos, floor + ph / 2, bz),
        make_part("body", bw, body_h, bw, CF.x_pos, floor + ph + body_h / 2, bz),
        make_part("lever", CF.width, lever_h, lever_d, CF.x_pos, top - lever_h / 2, bz - bw / 2 + lever_d / 2),
    ]
    sy = floor + ph + CF.height * spout_height
    tube = bw * 0.45
    nozzle_h, nozzle_w = tube * 1.5, tube * 1.2
    if spout_style.startswith("goose"):
        riser_h = top - lever_h - tube - sy
        riser_h = max(riser_h, tube)
        parts.append(make_part("spout_riser", tube, riser_h, tube, CF.x_pos, sy + riser_h / 2, bz + bw / 2 + tube / 2))
        arch_y = sy + riser_h + tube / 2
        arch_d = front - (bz + bw / 2)
        parts.append(make_part("spout_arch", tube, tube, arch_d, CF.x_pos, arch_y, front - arch_d / 2))
        drop = arch_y - sy
        parts.append(make_part("spout_drop", nozzle_w, drop, tube, CF.x_pos, sy + drop / 2 - tube / 2, front - tube / 2))
    else:
        arm_d = front - (bz + bw / 2) - nozzle_w
        parts.append(make_part("spout_arm", tube, tube, arm_d, CF.x_pos, sy, bz + bw / 2 + arm_d / 2))
        parts.append(make_part("nozzle", nozzle_w, nozzle_h, nozzle_w, CF.x_pos, sy - nozzle_h / 2 + tube / 2, front - nozzle_w / 2))
    return parts
