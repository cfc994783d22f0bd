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
    t = top_thickness * CF.height
    h = CF.height - t
    y_frame = CF.y_pos - CF.height / 2 + h / 2
    inner_w = CF.width * (1 - 2 * frame_inset)
    inner_d = CF.depth * (1 - 2 * frame_inset)
    bx = frame_width * CF.width
    bz = frame_width * CF.depth
    boards = [("frame_front", inner_w, bz, 0.0, (inner_d - bz) / 2), ("frame_back", inner_w, bz, 0.0, -(inner_d - bz) / 2)]
    if frame_style == "all_sides":
        boards.append(("frame_left", bx, inner_d - 2 * bz, -(inner_w - bx) / 2, 0.0))
        boards.append(("frame_right", bx, inner_d - 2 * bz, (inner_w - bx) / 2, 0.0))
    parts = [make_part("top_surface", CF.width, t, CF.depth, CF.x_pos, CF.y_pos + CF.height / 2 - t / 2, CF.z_pos)]
    for name, w, d, dx, dz in boards:
        parts.append(make_part(name, w, h, d, CF.x_pos + dx, y_frame, CF.z_pos + dz))
    return parts
