from typing import List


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
    tx = apron_thickness * CF.width
    tz = apron_thickness * CF.depth
    gap = drawer_gap * CF.width
    inner_w = CF.width - 2 * tx
    drawer_w = (inner_w - (num_drawers - 1) * gap) / num_drawers
    left_inner = CF.x_pos - CF.width / 2 + tx

    parts = [
        make_part("apron_left", tx, CF.height, CF.depth, CF.x_pos - CF.width / 2 + tx / 2, CF.y_pos, CF.z_pos),
        make_part("apron_right", tx, CF.height, CF.depth, CF.x_pos + CF.width / 2 - tx / 2, CF.y_pos, CF.z_pos),
    ]
    if has_back_apron:
        parts.append(make_part("apron_back", inner_w, CF.height, tz, CF.x_pos, CF.y_pos, CF.z_pos - CF.depth / 2 + tz / 2))
    front_z = CF.z_pos + CF.depth / 2 - tz / 2
    for i in range(num_drawers):
        x = left_inner + drawer_w / 2 + i * (drawer_w + gap)
        parts.append(make_part(f"drawer_{i}", drawer_w, CF.height, tz, x, CF.y_pos, front_z))
    return parts
