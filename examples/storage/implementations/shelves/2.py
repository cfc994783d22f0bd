from typing import List


def _slab_between(name: str, x0: float, x1: float, y0: float, y1: float, z0: float, z1: float) -> Part:
    return make_part(name, x1 - x0, y1 - y0, z1 - z0, (x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2)


def shelves(CF: CoordFrame, num_shelves: int = 3, panel_thickness: float = 0.04,
            shelf_depth: float = 0.9, has_back: bool = True) -> List[Part]:
    """
    Description: An open bookcase: a box of side, top and bottom panels with num_shelves horizontal shelves evenly spaced inside it, and an optional back panel; shelves run between the sides and start at the back.
    Parts:
        sides: two vertical panels flush with the left and right sides of the frame, as tall and deep as the frame.
        top_bottom: two horizontal panels between the sides, flush with the top and the bottom of the frame, as deep as the frame.
        shelves: num_shelves panels between the sides, dividing the space between bottom and top into equal compartments, touching the back panel (or the rear of the frame).
        back: an optional panel at the rear of the frame between sides, top and bottom.
        Valid options: [num_shelves + 4 + (1 if has_back else 0)]
    Parameters:
        num_shelves (int): number of internal shelves, range [1, 8].
        panel_thickness (float): thickness of all panels and shelves as a fraction of the smallest of the frame's width, height and depth, range [0.01, 0.4].
        shelf_depth (float): shelf depth as a fraction of the depth in front of the back panel, range [0.3, 1.0].
        has_back (bool): adds the back panel.
    """
    t = panel_thickness * min(CF.width, CF.height, CF.depth)
    x0, x1 = CF.x_pos - CF.width / 2, CF.x_pos + CF.width / 2
    y0, y1 = CF.y_pos - CF.height / 2, CF.y_pos + CF.height / 2
    z0, z1 = CF.z_pos - CF.depth / 2, CF.z_pos + CF.depth / 2
    parts = [_slab_between("side_left", x0, x0 + t, y0, y1, z0, z1),
             _slab_between("side_right", x1 - t, x1, y0, y1, z0, z1),
             _slab_between("bottom", x0 + t, x1 - t, y0, y0 + t, z0, z1),
             _slab_between("top", x0 + t, x1 - t, y1 - t, y1, z0, z1)]
    zs = z0
    if has_back:
        parts.append(_slab_between("back", x0 + t, x1 - t, y0 + t, y1 - t, z0, z0 + t))
        zs = z0 + t
    ze = zs + shelf_depth * (z1 - zs)
    levels = [y0 + t + (y1 - y0 - 2 * t) * (k + 1) / (num_shelves + 1) for k in range(num_shelves)]
    for k, yc in enumerate(levels):
        parts.append(_slab_between(f"shelf_{k}", x0 + t, x1 - t, yc - t / 2, yc + t / 2, zs, ze))
    return parts
