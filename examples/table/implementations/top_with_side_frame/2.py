from typing import List


def _from_bounds(name: str, lo: List[float], hi: List[float]) -> Part:
    return make_part(name, hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2],
                     (lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2)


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
    if frame_style not in ("all_sides", "long_sides"):
        raise ValueError(f"unknown frame_style '{frame_style}'")
    x0, x1 = CF.x_pos - CF.width / 2, CF.x_pos + CF.width / 2
    y0, y1 = CF.y_pos - CF.height / 2, CF.y_pos + CF.height / 2
    z0, z1 = CF.z_pos - CF.depth / 2, CF.z_pos + CF.depth / 2
    y_split = y1 - top_thickness * CF.height
    # the inner rectangle the frame boards follow
    fx0, fx1 = x0 + frame_inset * CF.width, x1 - frame_inset * CF.width
    fz0, fz1 = z0 + frame_inset * CF.depth, z1 - frame_inset * CF.depth
    tx = frame_width * CF.width
    tz = frame_width * CF.depth

    parts = [_from_bounds("top_surface", [x0, y_split, z0], [x1, y1, z1]),
             _from_bounds("frame_back", [fx0, y0, fz0], [fx1, y_split, fz0 + tz]),
             _from_bounds("frame_front", [fx0, y0, fz1 - tz], [fx1, y_split, fz1])]
    if frame_style == "all_sides":
        parts.append(_from_bounds("frame_left", [fx0, y0, fz0 + tz], [fx0 + tx, y_split, fz1 - tz]))
        parts.append(_from_bounds("frame_right", [fx1 - tx, y0, fz0 + tz], [fx1, y_split, fz1 - tz]))
    return parts
