# corpus: nightstand with a drawer layout enum mapped through a dict; BUG: raises ZeroDivisionError when drawer_layout is "single" (gap divides by count - 1)
# expect: ok
from typing import List

LAYOUT_COUNTS = {"single": 1, "pair": 2, "triple": 3}


def nightstand(CF: CoordFrame, drawer_layout: str = "pair", leg_height: float = 0.2,
               front_fill: float = 0.9, leg_size: float = 0.06) -> List[Part]:
    """
    Description: A nightstand: a box body on four legs with one, two or three drawer fronts
        spread over the front of the body with equal gaps between them.
    Parts:
        legs: four legs under the body.
        body: the box body.
        drawers: the drawer fronts.
        Valid options: [6, 7, 8]
    Parameters:
        drawer_layout (str): how many drawers the front holds, one of "single", "pair", "triple".
        leg_height (float): leg height as a fraction of the frame height, range [0.05, 0.4].
        front_fill (float): fraction of the body height covered by drawer fronts, range [0.6, 0.98].
        leg_size (float): leg side as a fraction of the frame width, range [0.03, 0.15].
    """
    if drawer_layout not in LAYOUT_COUNTS.keys():
        raise ValueError(f"drawer_layout must be one of {sorted(LAYOUT_COUNTS.keys())}")
    n = LAYOUT_COUNTS[drawer_layout]
    floor = CF.y_pos - CF.height / 2
    lh = CF.height * leg_height
    s = CF.width * leg_size
    front_t = CF.depth * 0.05
    body_d = CF.depth - front_t
    body_h = CF.height - lh
    back = CF.z_pos - CF.depth / 2
    parts = []
    for sx in (-1, 1):
        for sz in (-1, 1):
            parts.append(make_part("leg", s, lh, s, CF.x_pos + sx * (CF.width - s) / 2, floor + lh / 2,
                                   back + body_d / 2 + sz * (body_d - s) / 2))
    parts.append(make_part("body", CF.width, body_h, body_d, CF.x_pos, floor + lh + body_h / 2, back + body_d / 2))
    front_h = body_h * front_fill / n
    # fronts flush with the top and the bottom of the body, equal gaps in between
    gap = (body_h - n * front_h) / (n - 1)
    for i in range(n):
        y = floor + lh + front_h / 2 + i * (front_h + gap)
        parts.append(make_part(f"drawer_{i}", CF.width * 0.92, front_h, front_t, CF.x_pos, y, back + body_d + front_t / 2))
    return parts
