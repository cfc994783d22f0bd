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
    th = top_thickness * CF.height
    skirt_h = CF.height - th
    top_y = CF.y_pos + CF.height / 2 - th / 2
    skirt_y = CF.y_pos - CF.height / 2 + skirt_h / 2
    ix = frame_inset * CF.width
    iz = frame_inset * CF.depth
    fw_x = frame_width * CF.width
    fw_z = frame_width * CF.depth

    parts = [make_part("top_surface", CF.width, th, CF.depth, CF.x_pos, top_y, CF.z_pos)]
    run_x = CF.width - 2 * ix
    for name, sign in [("back", -1), ("front", 1)]:
        z = CF.z_pos + sign * (CF.depth / 2 - iz - fw_z / 2)
        parts.append(make_part(f"frame_{name}", run_x, skirt_h, fw_z, CF.x_pos, skirt_y, z))
    if frame_style == "all_sides":
        run_z = CF.depth - 2 * iz - 2 * fw_z
        for name, sign in [("left", -1), ("right", 1)]:
            x = CF.x_pos + sign * (CF.width / 2 - ix - fw_x / 2)
            parts.append(make_part(f"frame_{name}", fw_x, skirt_h, run_z, x, skirt_y, CF.z_pos))
    return parts
