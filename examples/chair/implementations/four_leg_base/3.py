from typing import List


def _cuboid(name: str, x0: float, x1: float, y0: float, y1: float, z0: float, z1: float) -> Part:
    return make_part(name, x1 - x0, y1 - y0, z1 - z0, (x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2)


def four_leg_base(CF: CoordFrame, leg_width: float = 0.08, leg_depth: float = 0.08,
                  stretcher_style: str = "h", stretcher_height: float = 0.3,
                  stretcher_thickness: float = 0.05) -> List[Part]:
    """
    Description: Four vertical legs standing in the corners of the frame, each as tall as the frame, optionally tied together by low bar stretchers.
    Parts:
        legs: four vertical legs, one in each corner of the frame, flush with its sides.
        stretchers: thin horizontal bars between the legs: none; one along z on each side ("side"); the two side bars plus a cross bar along x between them ("h"); or one between every pair of neighbouring legs ("box").
        Valid options: [4, 6, 7, 8]
    Parameters:
        leg_width (float): leg size along x as a fraction of the frame width, range [0.04, 0.3].
        leg_depth (float): leg size along z as a fraction of the frame depth, range [0.04, 0.3].
        stretcher_style (str): which stretchers join the legs, one of "none", "side", "h", "box".
        stretcher_height (float): height of the stretcher centres above the bottom of the frame, as a fraction of the frame height, range [0.1, 0.6].
        stretcher_thickness (float): vertical thickness of each stretcher as a fraction of the frame height, range [0.02, 0.1].
    """
    if stretcher_style not in ["none", "side", "h", "box"]:
        raise ValueError(f"unknown stretcher_style {stretcher_style}")
    x0 = CF.x_pos - CF.width / 2
    x1 = CF.x_pos + CF.width / 2
    y0 = CF.y_pos - CF.height / 2
    y1 = CF.y_pos + CF.height / 2
    z0 = CF.z_pos - CF.depth / 2
    z1 = CF.z_pos + CF.depth / 2
    lw = leg_width * CF.width
    ld = leg_depth * CF.depth

    parts = [
        _cuboid("leg_back_left", x0, x0 + lw, y0, y1, z0, z0 + ld),
        _cuboid("leg_back_right", x1 - lw, x1, y0, y1, z0, z0 + ld),
        _cuboid("leg_front_left", x0, x0 + lw, y0, y1, z1 - ld, z1),
        _cuboid("leg_front_right", x1 - lw, x1, y0, y1, z1 - ld, z1),
    ]
    if stretcher_style == "none":
        return parts

    yc = y0 + stretcher_height * CF.height
    t = stretcher_thickness * CF.height
    bw = 0.6 * lw
    bd = 0.6 * ld
    left_c = x0 + lw / 2
    right_c = x1 - lw / 2
    parts.append(_cuboid("stretcher_left", left_c - bw / 2, left_c + bw / 2, yc - t / 2, yc + t / 2, z0 + ld, z1 - ld))
    parts.append(_cuboid("stretcher_right", right_c - bw / 2, right_c + bw / 2, yc - t / 2, yc + t / 2, z0 + ld, z1 - ld))
    if stretcher_style == "h":
        parts.append(_cuboid("stretcher_cross", left_c + bw / 2, right_c - bw / 2, yc - t / 2, yc + t / 2,
                             CF.z_pos - bd / 2, CF.z_pos + bd / 2))
    if stretcher_style == "box":
        back_c = z0 + ld / 2
        front_c = z1 - ld / 2
        parts.append(_cuboid("stretcher_back", x0 + lw, x1 - lw, yc - t / 2, yc + t / 2, back_c - bd / 2, back_c + bd / 2))
        parts.append(_cuboid("stretcher_front", x0 + lw, x1 - lw, yc - t / 2, yc + t / 2, front_c - bd / 2, front_c + bd / 2))
    return parts
