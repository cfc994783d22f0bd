# corpus: cabinet with doors and shelves: early return for the open layout, dict enum table in the function, knob side chosen by a ternary on index parity, range(1, n + 1)
# expect: ok
from typing import List


def door_cabinet(CF: CoordFrame, door_layout: str = "double", num_shelves: int = 2,
                 wall: float = 0.025, knob_size: float = 0.04) -> List[Part]:
    """
    Description: A cupboard: a carcass of two sides, a top and a bottom with shelves inside,
        closed by one or two hinged doors with a knob each, or left open.
    Parts:
        carcass: left and right sides, top and bottom.
        shelves: interior shelves.
        doors: the doors, unless the cabinet is open.
        knobs: one knob per door.
        Valid options: [num_shelves + 4, num_shelves + 6, num_shelves + 8]
    Parameters:
        door_layout (str): how the front is closed, one of "open", "single", "double".
        num_shelves (int): number of interior shelves, range [1, 5].
        wall (float): panel thickness as a fraction of the frame width, range [0.01, 0.06].
        knob_size (float): knob size as a fraction of the frame width, range [0.02, 0.08].
    """
    doors_for = {"open": 0, "single": 1, "double": 2}
    n_doors = doors_for[door_layout]
    t = CF.width * wall
    knob = CF.width * knob_size
    front_extra = 0.0 if n_doors == 0 else t + knob * 0.5
    body_d = CF.depth - front_extra
    back = CF.z_pos - CF.depth / 2
    bz = back + body_d / 2
    floor = CF.y_pos - CF.height / 2
    inner_w = CF.width - 2 * t
    inner_h = CF.height - 2 * t
    parts = [
        make_part("left_side", t, CF.height, body_d, CF.x_pos - (CF.width - t) / 2, CF.y_pos, bz),
        make_part("right_side", t, CF.height, body_d, CF.x_pos + (CF.width - t) / 2, CF.y_pos, bz),
        make_part("top", inner_w, t, body_d, CF.x_pos, floor + CF.height - t / 2, bz),
        make_part("bottom", inner_w, t, body_d, CF.x_pos, floor + t / 2, bz),
    ]
    pitch = inner_h / (num_shelves + 1)
    for k in range(1, num_shelves + 1):
        parts.append(make_part(f"shelf_{k}", inner_w, t, body_d - t, CF.x_pos, floor + t + k * pitch, bz + t / 2))
    if n_doors == 0:
        return parts
    door_w = CF.width / n_doors
    door_z = back + body_d + t / 2
    for i in range(n_doors):
        x = CF.x_pos - CF.width / 2 + door_w * (i + 0.5)
        parts.append(make_part(f"door_{i}", door_w, CF.height, t, x, CF.y_pos, door_z))
        # knob on the free edge: right edge for the left door, left edge otherwise
        edge = 1 if i % 2 == 0 and n_doors > 1 else -1
        kx = x + edge * (door_w / 2 - knob)
        parts.append(make_part(f"knob_{i}", knob, knob, knob * 0.5, kx, CF.y_pos, door_z + t / 2 + knob * 0.25))
    return parts
