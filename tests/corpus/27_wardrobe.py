# corpus: wardrobe: door edge list built then trimmed with pop(), insert(0, ...) for the plinth, zip of edges[:-1] and edges[1:], ternary on a zero drawer count
# expect: ok
from typing import List


def wardrobe(CF: CoordFrame, num_doors: int = 2, num_drawers: int = 2, drawer_zone: float = 0.25,
             plinth_height: float = 0.05, wall: float = 0.02) -> List[Part]:
    """
    Description: A wardrobe: a carcass on a plinth with a hanging rail inside, a row of hinged
        doors across the upper part of the front and drawers stacked below them. With no
        drawers the doors run the full height of the carcass.
    Parts:
        plinth: the base under the carcass.
        carcass: left and right sides, top, bottom and back.
        rail: the hanging rail.
        doors: the hinged doors.
        drawers: drawer fronts under the doors.
        Valid options: [7 + num_doors + num_drawers]
    Parameters:
        num_doors (int): number of doors, range [1, 4].
        num_drawers (int): number of drawers under the doors, range [0, 3].
        drawer_zone (float): height of the drawer row as a fraction of the carcass height, range [0.1, 0.4].
        plinth_height (float): plinth height as a fraction of the frame height, range [0.02, 0.1].
        wall (float): panel thickness as a fraction of the frame width, range [0.01, 0.05].
    """
    t = CF.width * wall
    ph = CF.height * plinth_height
    floor = CF.y_pos - CF.height / 2
    body_h = CF.height - ph
    body_y = floor + ph + body_h / 2
    body_d = CF.depth - t
    back = CF.z_pos - CF.depth / 2
    bz = back + body_d / 2
    front_z = back + body_d + t / 2
    parts = [
        make_part("left_side", t, body_h, body_d, CF.x_pos - (CF.width - t) / 2, body_y, bz),
        make_part("right_side", t, body_h, body_d, CF.x_pos + (CF.width - t) / 2, body_y, bz),
        make_part("top", CF.width - 2 * t, t, body_d, CF.x_pos, floor + CF.height - t / 2, bz),
        make_part("bottom", CF.width - 2 * t, t, body_d, CF.x_pos, floor + ph + t / 2, bz),
        make_part("back", CF.width - 2 * t, body_h - 2 * t, t, CF.x_pos, body_y, back + t / 2),
    ]
    parts.insert(0, make_part("plinth", CF.width - 2 * t, ph, body_d - 2 * t, CF.x_pos, floor + ph / 2, bz))
    zone = body_h * drawer_zone if num_drawers > 0 else 0.0
    door_bottom = floor + ph + zone
    door_h = CF.height - ph - zone
    rail_y = floor + CF.height - t - door_h * 0.1
    parts.append(make_part("hanging_rail", CF.width - 2 * t, t, t, CF.x_pos, rail_y, bz))

    edges = [CF.x_pos - CF.width / 2 + CF.width * i / num_doors for i in range(num_doors + 2)]
    edges.pop()  # one edge too many from range(num_doors + 2)
    for i, (x0, x1) in enumerate(zip(edges[:-1], edges[1:])):
        parts.append(make_part(f"door_{i}", x1 - x0, door_h, t, (x0 + x1) / 2, door_bottom + door_h / 2, front_z))
    if num_drawers > 0:
        dh = zone / num_drawers
        for j in range(num_drawers):
            parts.append(make_part(f"drawer_{j}", CF.width, dh, t, CF.x_pos, floor + ph + dh * (j + 0.5), front_z))
    return parts
