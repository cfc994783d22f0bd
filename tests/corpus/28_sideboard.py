# corpus: sideboard with weighted bays from a module-level weight list; BUG: raises IndexError when num_bays exceeds the hard-coded table (default 3, +1 = 4)
# expect: ok
from typing import List

BAY_WEIGHTS = [1.0, 1.5, 1.0]
LEG_HEIGHT = 0.18


def sideboard(CF: CoordFrame, num_bays: int = 3, top_overhang: float = 0.02,
              leg_size: float = 0.04, center_drawers: bool = True) -> List[Part]:
    """
    Description: A sideboard on four short legs: a body with a top, divided into bays of
        different widths; the middle bay holds two drawers and the others a door each.
    Parts:
        legs: four short legs.
        body: the carcass block and the top.
        fronts: a door per bay, or two drawers for the middle bay.
        Valid options: [num_bays + 6, num_bays + 7]
    Parameters:
        num_bays (int): number of bays across the front, range [2, 5].
        top_overhang (float): overhang of the top as a fraction of the frame width, range [0.0, 0.05].
        leg_size (float): leg side as a fraction of the frame width, range [0.02, 0.08].
        center_drawers (bool): fills the middle bay with two drawers instead of a door.
    """
    floor = CF.y_pos - CF.height / 2
    leg_h = CF.height * LEG_HEIGHT
    top_t = CF.height * 0.04
    oh = CF.width * top_overhang
    body_w = CF.width - 2 * oh
    front_t = CF.depth * 0.04
    body_d = CF.depth - oh - front_t
    body_h = CF.height - leg_h - top_t
    back = CF.z_pos - CF.depth / 2
    s = CF.width * leg_size
    parts = []
    for sx in (-1, 1):
        for sz in (-1, 1):
            parts.append(make_part("leg", s, leg_h, s, CF.x_pos + sx * (body_w - s) / 2, floor + leg_h / 2,
                                   back + body_d / 2 + sz * (body_d - s) / 2))
    parts.append(make_part("body", body_w, body_h, body_d, CF.x_pos, floor + leg_h + body_h / 2, back + body_d / 2))
    parts.append(make_part("top", CF.width, top_t, CF.depth, CF.x_pos, floor + CF.height - top_t / 2, CF.z_pos))
    total = sum(BAY_WEIGHTS[i] for i in range(num_bays))
    x = CF.x_pos - body_w / 2
    middle = num_bays // 2
    fz = back + body_d + front_t / 2
    for i in range(num_bays):
        w = body_w * BAY_WEIGHTS[i] / total
        cx = x + w / 2
        if center_drawers and i == middle:
            for j in range(2):
                parts.append(make_part(f"bay{i}_drawer{j}", w, body_h / 2, front_t, cx,
                                       floor + leg_h + body_h * (0.25 + 0.5 * j), fz))
        else:
            parts.append(make_part(f"bay{i}_door", w, body_h, front_t, cx, floor + leg_h + body_h / 2, fz))
        x += w
    return parts
