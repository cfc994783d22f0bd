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
    side_w = apron_thickness * CF.width
    board_d = apron_thickness * CF.depth
    gap = drawer_gap * CF.width
    usable = CF.width - 2 * side_w
    drawer_w = (usable - gap * (num_drawers - 1)) / num_drawers
    parts = [make_part("side_apron_left", side_w, CF.height, CF.depth, CF.x_pos - CF.width / 2 + side_w / 2, CF.y_pos, CF.z_pos),
             make_part("side_apron_right", side_w, CF.height, CF.depth, CF.x_pos + CF.width / 2 - side_w / 2, CF.y_pos, CF.z_pos)]
    if has_back_apron:
        parts.append(make_part("back_apron", usable, CF.height, board_d, CF.x_pos, CF.y_pos, CF.z_pos - CF.depth / 2 + board_d / 2))
    # how many drawer fronts fit across the opening
    count = (usable + gap) / (drawer_w + gap)
    for i in range(count):
        x = CF.x_pos - usable / 2 + drawer_w / 2 + i * (drawer_w + gap)
        parts.append(make_part(f"drawer_{i}", drawer_w, CF.height, board_d, x, CF.y_pos, CF.z_pos + CF.depth / 2 - board_d / 2))
    return parts
