# corpus: open shelving unit: while True loop with break, continue to skip a shelf, counter augmented assignment, optional back panel, int() truncation of a float index
# expect: ok
from typing import List


def open_shelves(CF: CoordFrame, num_shelves: int = 3, board: float = 0.03,
                 tall_bay: bool = False, has_back: bool = True) -> List[Part]:
    """
    Description: An open shelving unit: two full-height sides, a top and a bottom board, evenly
        spaced shelves between them and an optional back panel. A tall bay leaves out the
        shelf nearest the middle.
    Parts:
        sides: left and right uprights.
        boards: top and bottom boards.
        shelves: interior shelves.
        back: optional back panel.
        Valid options: [num_shelves + 3, num_shelves + 4, num_shelves + 5]
    Parameters:
        num_shelves (int): number of interior shelf positions, range [1, 6].
        board (float): board thickness as a fraction of the frame height, range [0.01, 0.06].
        tall_bay (bool): leaves out the middle shelf to make a tall bay.
        has_back (bool): closes the back with a thin panel.
    """
    t = CF.height * board
    side_t = min(t, CF.width * 0.1)
    floor = CF.y_pos - CF.height / 2
    back_t = t * 0.3 if has_back else 0.0
    shelf_d = CF.depth - back_t
    shelf_z = CF.z_pos + back_t / 2
    inner_w = CF.width - 2 * side_t
    parts = [
        make_part("left_side", side_t, CF.height, CF.depth, CF.x_pos - (CF.width - side_t) / 2, CF.y_pos, CF.z_pos),
        make_part("right_side", side_t, CF.height, CF.depth, CF.x_pos + (CF.width - side_t) / 2, CF.y_pos, CF.z_pos),
        make_part("bottom_board", inner_w, t, shelf_d, CF.x_pos, floor + t / 2, shelf_z),
        make_part("top_board", inner_w, t, shelf_d, CF.x_pos, floor + CF.height - t / 2, shelf_z),
    ]
    skip = int((num_shelves - 1) / 2) if tall_bay and num_shelves >= 2 else -1
    pitch = (CF.height - t) / (num_shelves + 1)
    k = 0
    while True:
        if k >= num_shelves:
            break
        if k == skip:
            k += 1
            continue
        y = floor + t / 2 + (k + 1) * pitch
        parts.append(make_part(f"shelf_{k}", inner_w, t, shelf_d, CF.x_pos, y, shelf_z))
        k += 1
    if has_back:
        parts.append(make_part("back_panel", inner_w, CF.height - 2 * t, back_t, CF.x_pos, CF.y_pos,
                               CF.z_pos - CF.depth / 2 + back_t / 2))
    return parts
