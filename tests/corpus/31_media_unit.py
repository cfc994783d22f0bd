# corpus: low media unit: math.ceil door count matched by (n + 1) // 2 in Valid options, alternating doors by i % 2, dividers from range(1, n), min/max over bay centres
# expect: ok
from typing import List
import math


def media_unit(CF: CoordFrame, num_bays: int = 3, board: float = 0.025, doors_on_ends: bool = True,
               door_gap: float = 0.004) -> List[Part]:
    """
    Description: A low media unit: a long box (top, bottom and two ends) divided into equal bays
        by vertical dividers; every other bay, starting from the outer bays, is closed by a door
        and the rest are open.
    Parts:
        case: top, bottom, left end, right end.
        dividers: num_bays - 1 vertical dividers.
        doors: doors on alternate bays.
        Valid options: [num_bays + 3 + (num_bays + 1) // 2, num_bays + 3 + num_bays // 2]
    Parameters:
        num_bays (int): number of bays, range [2, 6].
        board (float): board thickness as a fraction of the frame height, range [0.01, 0.06].
        doors_on_ends (bool): doors start on the outer bays; otherwise on the inner ones.
        door_gap (float): gap around each door as a fraction of the frame width, range [0.0, 0.01].
    """
    t = CF.height * board
    ft = t * 0.8
    case_d = CF.depth - ft
    back = CF.z_pos - CF.depth / 2
    cz = back + case_d / 2
    floor = CF.y_pos - CF.height / 2
    inner_w = CF.width - 2 * t
    inner_h = CF.height - 2 * t
    parts = [
        make_part("top", CF.width, t, case_d, CF.x_pos, floor + CF.height - t / 2, cz),
        make_part("bottom", CF.width, t, case_d, CF.x_pos, floor + t / 2, cz),
        make_part("left_end", t, inner_h, case_d, CF.x_pos - (CF.width - t) / 2, CF.y_pos, cz),
        make_part("right_end", t, inner_h, case_d, CF.x_pos + (CF.width - t) / 2, CF.y_pos, cz),
    ]
    bay_w = (inner_w - (num_bays - 1) * t) / num_bays
    left_inner = CF.x_pos - inner_w / 2
    for i in range(1, num_bays):
        x = left_inner + i * bay_w + (i - 0.5) * t
        parts.append(make_part("divider_" + str(i), t, inner_h, case_d, x, CF.y_pos, cz))
    centres = [left_inner + bay_w / 2 + i * (bay_w + t) for i in range(num_bays)]
    assert min(centres) > CF.x_pos - CF.width / 2 and max(centres) < CF.x_pos + CF.width / 2
    n_doors = math.ceil(num_bays / 2) if doors_on_ends else num_bays // 2
    first = 0 if doors_on_ends else 1
    gap = CF.width * door_gap
    made = 0
    for i, cx in enumerate(centres):
        if i % 2 != first:
            continue
        parts.append(make_part(f"door_{i}", bay_w + t - gap, CF.height - 2 * gap, ft, cx, CF.y_pos, back + case_d + ft / 2))
        made += 1
    assert made == n_doors
    return parts
