from typing import List


def _panel(name: str, x0: float, x1: float, z0: float, z1: float, CF: CoordFrame) -> Part:
    return make_part(name, x1 - x0, CF.height, z1 - z0, (x0 + x1) / 2, CF.y_pos, (z0 + z1) / 2)


def drawer_apron(CF: CoordFrame, num_drawers: int = 2, apron_thickness: float = 0.06,
                 drawer_gap: float = 0.02, has_back_apron: bool = True) -> List[Part]:
    """
    Description: The apron box under a desk or dining-table top with drawers in its front: side aprons at the left and right, an optional back apron, and a row of drawer fronts side by side across the front.
    Parts:
        side_aprons: two boards along z as tall and deep as the frame, flush with its left and right sides.
        back_apron: an optional board along x between the side aprons at the back of the frame.
        drawers: num_drawers equal drawer fronts between the side aprons at the front of the frame, as tall as the frame, separated by equal gaps.
        Valid options: [num_drawers + 2 + (1 if has_back_apron else 0)]
    Parameters:
        num_drawers (int): number of drawer fronts, range [1, 4].
        apron_thickness (float): board thickness as a fraction of the frame width (side aprons) or depth (back apron and drawer fronts), range [0.02, 0.2].
        drawer_gap (float): gap between neighbouring drawer fronts as a fraction of the frame width, range [0.0, 0.05].
        has_back_apron (bool): adds the back apron.
    """
    x0 = CF.x_pos - CF.width / 2
    x1 = CF.x_pos + CF.width / 2
    z0 = CF.z_pos - CF.depth / 2
    z1 = CF.z_pos + CF.depth / 2
    sw = apron_thickness * CF.width
    fd = apron_thickness * CF.depth
    parts = [_panel("side_left", x0, x0 + sw, z0, z1, CF), _panel("side_right", x1 - sw, x1, z0, z1, CF)]
    if has_back_apron:
        parts.append(_panel("back", x0 + sw, x1 - sw, z0, z0 + fd, CF))
    g = drawer_gap * CF.width
    dw = ((x1 - sw) - (x0 + sw) - g * (num_drawers - 1)) / num_drawers
    cursor = x0 + sw
    for i in range(num_drawers):
        parts.append(_panel(f"drawer_{i}", cursor, cursor + dw, z1 - fd, z1, CF))
        cursor = cursor + dw + g
    return parts
