from typing import List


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
    bottom = CF.y_pos - CF.height / 2
    top = CF.y_pos + CF.height / 2
    back_z = CF.z_pos - CF.depth / 2
    inner_w = CF.width - 2 * t

    parts = [
        make_part("side_left", t, CF.height, CF.depth, CF.x_pos - CF.width / 2 + t / 2, CF.y_pos, CF.z_pos),
        make_part("side_right", t, CF.height, CF.depth, CF.x_pos + CF.width / 2 - t / 2, CF.y_pos, CF.z_pos),
        make_part("top", inner_w, t, CF.depth, CF.x_pos, top - t / 2, CF.z_pos),
        make_part("bottom", inner_w, t, CF.depth, CF.x_pos, bottom + t / 2, CF.z_pos),
    ]
    back_t = t if has_back else 0.0
    if has_back:
        parts.append(make_part("back", inner_w, CF.height - 2 * t, t, CF.x_pos, CF.y_pos, back_z + t / 2))

    sd = shelf_depth * (CF.depth - back_t)
    inner_h = CF.height - 2 * t
    for i in range(1, num_shelves + 1):
        y = bottom + t + i * inner_h / (num_shelves + 1)
        parts.append(make_part(f"shelf_{i}", inner_w, t, sd, CF.x_pos, y, back_z + back_t + sd / 2))
    return parts
