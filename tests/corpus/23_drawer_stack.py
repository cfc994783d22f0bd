# corpus: chest of drawers carcass: nested helper def that appends to an enclosing list, conditional handle depth, f"{i:02d}" names, sum() check over a generator
# expect: ok
from typing import List


def drawer_chest(CF: CoordFrame, num_drawers: int = 4, panel_thickness: float = 0.03,
                 drawer_gap: float = 0.01, has_handles: bool = True,
                 handle_width: float = 0.3) -> List[Part]:
    """
    Description: A chest of drawers: a box carcass (two sides, top, bottom and back) with equal
        drawer fronts stacked in the front opening, each with an optional handle that sticks
        out at the front.
    Parts:
        carcass: left side, right side, top, bottom and back panels.
        drawer_fronts: one drawer box per drawer, seen as its front.
        handles: one handle per drawer front.
        Valid options: [5 + num_drawers * (2 if has_handles else 1)]
    Parameters:
        num_drawers (int): number of drawers, range [2, 8].
        panel_thickness (float): carcass panel thickness as a fraction of the frame width, range [0.01, 0.08].
        drawer_gap (float): gap between drawer fronts as a fraction of the frame height, range [0.0, 0.03].
        has_handles (bool): puts a handle on each drawer front.
        handle_width (float): handle width as a fraction of the drawer width, range [0.1, 0.6].
    """
    parts: List[Part] = []

    def add(name: str, w: float, h: float, d: float, x: float, y: float, z: float) -> None:
        parts.append(make_part(name, w, h, d, x, y, z))

    t = CF.width * panel_thickness
    handle_d = min(CF.depth * 0.06, 0.04) if has_handles else 0.0
    body_d = CF.depth - handle_d
    back = CF.z_pos - CF.depth / 2
    body_z = back + body_d / 2
    left = CF.x_pos - CF.width / 2
    floor = CF.y_pos - CF.height / 2
    add("left_side", t, CF.height, body_d, left + t / 2, CF.y_pos, body_z)
    add("right_side", t, CF.height, body_d, left + CF.width - t / 2, CF.y_pos, body_z)
    add("top", CF.width - 2 * t, t, body_d, CF.x_pos, floor + CF.height - t / 2, body_z)
    add("bottom", CF.width - 2 * t, t, body_d, CF.x_pos, floor + t / 2, body_z)
    add("back", CF.width - 2 * t, CF.height - 2 * t, t, CF.x_pos, CF.y_pos, back + t / 2)

    opening = CF.height - 2 * t
    gap = CF.height * drawer_gap
    front_h = (opening - (num_drawers + 1) * gap) / num_drawers
    front_w = CF.width - 2 * t - 2 * gap
    front_d = body_d - t  # the drawer box runs back to the back panel
    front_z = back + t + front_d / 2
    for i in range(num_drawers):
        y = floor + t + gap + front_h / 2 + i * (front_h + gap)
        add(f"drawer_front_{i:02d}", front_w, front_h, front_d, CF.x_pos, y, front_z)
        if has_handles:
            add(f"handle_{i:02d}", front_w * handle_width, min(front_h * 0.2, 0.03), handle_d,
                CF.x_pos, y, back + body_d + handle_d / 2)
    fronts = [p for p in parts if p.name.startswith("drawer_front")]
    assert abs(sum(f.height for f in fronts) + (num_drawers + 1) * gap - opening) < 1e-9
    return parts
