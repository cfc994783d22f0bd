from typing import List


def top_with_side_frame(CF: CoordFrame, top_thickness: float = 0.4, frame_width: float = 0.05,
                        frame_inset: float = 0.05, frame_style: str = "all_sides") -> List[Part]:
    """
    Description: A table top with a skirt: one flat top slab covering the frame, and under it a rim of frame boards set back from the edge of the top, on all four sides or only on the front and back.
    Parts:
        top: one slab as wide and deep as the frame, in the upper part of the frame.
        frame: boards under the top reaching the bottom of the frame: front and back boards along x, plus (for "all_sides") left and right boards along z between them; all are inset from the edges of the top by the same margin.
        Valid options: [1 + (4 if frame_style == "all_sides" else 2)]
    Parameters:
        top_thickness (float): height of the top slab as a fraction of the frame height, range [0.1, 0.9].
        frame_width (float): thickness of the frame boards as a fraction of the frame depth (front and back) or width (left and right), range [0.02, 0.2].
        frame_inset (float): set-back of the frame from the edges of the top as a fraction of the frame width and depth, range [0.0, 0.2].
        frame_style (str): which sides have a frame board, one of "all_sides", "long_sides".
    """
    top_h = CF.height * top_thickness
    board_h = CF.height - top_h
    board_y = CF.y_pos - CF.height / 2 + board_h / 2
    board_x = CF.width * frame_width
    board_z = CF.depth * frame_width
    # boards sit flush with the edge of the top
    off_z = CF.depth / 2 - board_z / 2
    off_x = CF.width / 2 - board_x / 2
    parts = [make_part("top", CF.width, top_h, CF.depth, CF.x_pos, CF.y_pos + CF.height / 2 - top_h / 2, CF.z_pos)]
    parts.append(make_part("top_frame", CF.width, board_h, board_z, CF.x_pos, board_y, CF.z_pos - off_z))
    parts.append(make_part("top_frame", CF.width, board_h, board_z, CF.x_pos, board_y, CF.z_pos + off_z))
    if frame_style == "all_sides":
        parts.append(make_part("top_frame", board_x, board_h, CF.depth - 2 * board_z, CF.x_pos - off_x, board_y, CF.z_pos))
        parts.append(make_part("top_frame", board_x, board_h, CF.depth - 2 * board_z, CF.x_pos + off_x, board_y, CF.z_pos))
    return parts
