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
    thick = min(CF.width, CF.height, CF.depth) * panel_thickness
    W, H, D = CF.width, CF.height, CF.depth
    y_bottom = CF.y_pos - H / 2
    z_rear = CF.z_pos - D / 2
    carcass = [
        make_part("frame_panel", thick, H, D, CF.x_pos - W / 2 + thick / 2, CF.y_pos, CF.z_pos),
        make_part("frame_panel", thick, H, D, CF.x_pos + W / 2 - thick / 2, CF.y_pos, CF.z_pos),
        make_part("frame_panel", W - 2 * thick, thick, D, CF.x_pos, y_bottom + thick / 2, CF.z_pos),
        make_part("frame_panel", W - 2 * thick, thick, D, CF.x_pos, CF.y_pos + H / 2 - thick / 2, CF.z_pos),
    ]
    if has_back:
        carcass.append(make_part("frame_panel", W - 2 * thick, H - 2 * thick, thick, CF.x_pos, CF.y_pos, z_rear + thick / 2))
    start_z = z_rear + (thick if has_back else 0.0)
    depth = shelf_depth * (CF.z_pos + D / 2 - start_z)
    compartment = (H - 2 * thick) / (num_shelves + 1)
    shelf_list = [make_part("shelf", W - 2 * thick, thick, depth, CF.x_pos, y_bottom + thick + (k + 1) * compartment,
                            start_z + depth / 2) for k in range(num_shelves)]
    return carcass + shelf_list
