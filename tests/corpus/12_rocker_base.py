# corpus: rocking-chair base: curved runners as stepped blocks using math.radians/cos, min()/max() over lists, list index() lookup, legs standing on the runners
# expect: ok
from typing import List
import math


def rocker_base(CF: CoordFrame, num_segments: int = 7, arc_degrees: float = 35.0,
                rocker_rise: float = 0.2, runner_thickness: float = 0.08,
                leg_width: float = 0.08) -> List[Part]:
    """
    Description: A rocking-chair base: on each side a curved rocker runner, built from short
        blocks whose bottoms follow a circular arc, with a front and a back leg standing on it.
    Parts:
        runners: num_segments blocks per side following the rocker arc.
        legs: a front and a back leg on each side, from the runner up to the top of the frame.
        Valid options: [2 * num_segments + 4]
    Parameters:
        num_segments (int): blocks per rocker runner, range [3, 15].
        arc_degrees (float): angle swept by the rocker arc, range [10.0, 60.0].
        rocker_rise (float): how far the runner ends lift off the floor, as a fraction of the frame height, range [0.05, 0.35].
        runner_thickness (float): runner block height as a fraction of the frame height, range [0.03, 0.15].
        leg_width (float): leg side as a fraction of the frame width, range [0.04, 0.2].
    """
    seg = CF.depth / num_segments
    back = CF.z_pos - CF.depth / 2
    floor = CF.y_pos - CF.height / 2
    top = CF.y_pos + CF.height / 2
    half = CF.depth / 2
    zs = [back + seg * (k + 0.5) for k in range(num_segments)]
    raw = [1 - math.cos(math.radians(arc_degrees) / 2 * (z - CF.z_pos) / half) for z in zs]
    lo, hi = min(raw), max(raw)
    lift = [(r - lo) / (hi - lo) * CF.height * rocker_rise for r in raw]
    t = CF.height * runner_thickness
    lw = CF.width * leg_width
    parts = []
    for sign in (-1, 1):
        x = CF.x_pos + sign * (CF.width / 2 - lw / 2)
        for k, z in enumerate(zs):
            parts.append(make_part(f"runner_{'l' if sign < 0 else 'r'}{k}", lw, t, seg, x, floor + lift[k] + t / 2, z))
    # legs stand on the second block from each end
    for sign in (-1, 1):
        x = CF.x_pos + sign * (CF.width / 2 - lw / 2)
        for k in (1, num_segments - 2):
            base_y = floor + lift[k] + t
            leg_h = top - base_y
            z = zs[k]
            parts.append(make_part("leg", lw, leg_h, min(lw, seg), x, base_y + leg_h / 2, z))
    lowest = lift.index(min(lift))
    assert parts[lowest].y_pos - t / 2 == floor or abs(parts[lowest].y_pos - t / 2 - floor) < 1e-12
    return parts
