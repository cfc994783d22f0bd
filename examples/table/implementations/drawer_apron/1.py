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
    side_t = CF.width * apron_thickness
    board_t = CF.depth * apron_thickness
    opening = CF.width - 2 * side_t
    gap = CF.width * drawer_gap
    each = (opening - gap * (num_drawers - 1)) / num_drawers
    x_start = CF.x_pos - opening / 2

    sides = [make_part("side_apron", side_t, CF.height, CF.depth, CF.x_pos + s * (CF.width - side_t) / 2, CF.y_pos, CF.z_pos)
             for s in (-1, 1)]
    back = [make_part("back_apron", opening, CF.height, board_t, CF.x_pos, CF.y_pos,
                      CF.z_pos - (CF.depth - board_t) / 2)] if has_back_apron else []
    fronts = [make_part(f"drawer_front_{k}", each, CF.height, board_t, x_start + k * (each + gap) + each / 2,
                        CF.y_pos, CF.z_pos + (CF.depth - board_t) / 2) for k in range(num_drawers)]
    return sides + back + fronts
