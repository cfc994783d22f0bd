# corpus: articulated desk lamp: joint angles with math.radians/cos/sin, raw boxes as tuples then fitted to the frame with min()/max() generators and a nested helper reading enclosing scale factors
# expect: ok
from typing import List, Tuple
import math


def desk_lamp(CF: CoordFrame, lower_angle: float = 70.0, upper_angle: float = 20.0,
              arm_ratio: float = 1.0, head_size: float = 0.25, base_height: float = 0.08) -> List[Part]:
    """
    Description: An articulated desk lamp seen from the side: a base, a lower arm rising at
        lower_angle, an elbow joint, an upper arm leaning forward at upper_angle and a head
        hanging at its end. Each arm is shown as the box around it; the whole lamp is
        stretched to fill the frame.
    Parts:
        base: the weighted base.
        arms: the lower arm, the elbow and the upper arm.
        head: the lamp head.
        Valid options: [5]
    Parameters:
        lower_angle (float): angle of the lower arm above the horizontal in degrees, range [45.0, 90.0].
        upper_angle (float): angle of the upper arm above the horizontal in degrees, range [-30.0, 45.0].
        arm_ratio (float): length of the upper arm relative to the lower arm, range [0.6, 1.5].
        head_size (float): head size relative to the lower arm length, range [0.1, 0.5].
        base_height (float): base height relative to the lower arm length, range [0.03, 0.2].
    """
    L1 = 1.0
    L2 = L1 * arm_ratio
    t = 0.06
    a1, a2 = math.radians(lower_angle), math.radians(upper_angle)
    p0 = (0.0, base_height)
    p1 = (p0[0] + L1 * math.cos(a1), p0[1] + L1 * math.sin(a1))
    p2 = (p1[0] + L2 * math.cos(a2), p1[1] + L2 * math.sin(a2))
    hs = head_size * L1
    raw: List[Tuple[str, float, float, float, float]] = [
        ("base", 0.0, base_height / 2, 0.5, base_height),
        ("lower_arm", (p0[0] + p1[0]) / 2, (p0[1] + p1[1]) / 2, abs(p1[0] - p0[0]) + t, abs(p1[1] - p0[1]) + t),
        ("elbow", p1[0], p1[1], t * 2, t * 2),
        ("upper_arm", (p1[0] + p2[0]) / 2, (p1[1] + p2[1]) / 2, abs(p2[0] - p1[0]) + t, abs(p2[1] - p1[1]) + t),
        ("head", p2[0], p2[1] - hs / 2, hs, hs),
    ]
    x_lo = min(cx - w / 2 for _, cx, _, w, _ in raw)
    x_hi = max(cx + w / 2 for _, cx, _, w, _ in raw)
    y_lo = min(cy - h / 2 for _, _, cy, _, h in raw)
    y_hi = max(cy + h / 2 for _, _, cy, _, h in raw)
    sx = CF.width / (x_hi - x_lo)
    sy = CF.height / (y_hi - y_lo)
    depths = {"base": 1.0, "head": 0.7}

    def fit(name: str, cx: float, cy: float, w: float, h: float) -> Part:
        x = CF.x_pos - CF.width / 2 + (cx - x_lo) * sx
        y = CF.y_pos - CF.height / 2 + (cy - y_lo) * sy
        d = CF.depth * depths.get(name, 0.25)
        return make_part(name, w * sx, h * sy, d, x, y, CF.z_pos)

    return [fit(name, cx, cy, w, h) for name, cx, cy, w, h in raw]
