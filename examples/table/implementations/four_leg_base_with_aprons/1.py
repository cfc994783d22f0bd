from typing import List


def four_leg_base_with_aprons(CF: CoordFrame, leg_width: float = 0.06, leg_depth: float = 0.06,
                              apron_height: float = 0.12, stretcher_style: str = "h",
                              stretcher_height: float = 0.2) -> List[Part]:
    """
    Description: A classic table base: four full-height legs in the corners of the frame, joined under the top by four aprons that run between the legs, optionally braced lower down by stretchers.
    Parts:
        legs: four vertical legs, one in each corner of the frame, flush with its sides.
        aprons: four boards at the top of the frame between neighbouring legs (front and back along x, left and right along z), on the leg centre lines, half as thick as the legs.
        stretchers: none; the same four bars at stretcher height ("box"); or a bar along z on each side plus a cross bar along x between them ("h").
        Valid options: [8, 11, 12]
    Parameters:
        leg_width (float): leg size along x as a fraction of the frame width, range [0.02, 0.2].
        leg_depth (float): leg size along z as a fraction of the frame depth, range [0.02, 0.3].
        apron_height (float): height of the aprons as a fraction of the frame height, range [0.03, 0.3].
        stretcher_style (str): lower bracing, one of "none", "box", "h".
        stretcher_height (float): height of the stretcher centres above the bottom of the frame as a fraction of the frame height (stretchers are 4% of the frame height thick), range [0.05, 0.6].
    """
    W, H, D = CF.width, CF.height, CF.depth
    leg_w = W * leg_width
    leg_d = D * leg_depth
    y_top = CF.y_pos + H / 2
    apron_h = H * apron_height
    # aprons hang just below the top of the frame
    apron_y = y_top + apron_h / 2

    legs = []
    for sx in (-1, 1):
        for sz in (-1, 1):
            legs.append(make_part("leg", leg_w, H, leg_d, CF.x_pos + sx * (W - leg_w) / 2, CF.y_pos, CF.z_pos + sz * (D - leg_d) / 2))

    aprons = [make_part("apron", W - 2 * leg_w, apron_h, leg_d / 2, CF.x_pos, apron_y, CF.z_pos + sz * (D - leg_d) / 2) for sz in (-1, 1)]
    aprons += [make_part("apron", leg_w / 2, apron_h, D - 2 * leg_d, CF.x_pos + sx * (W - leg_w) / 2, apron_y, CF.z_pos) for sx in (-1, 1)]

    stretchers = []
    s_y = CF.y_pos - H / 2 + stretcher_height * H
    s_t = 0.04 * H
    if stretcher_style == "box":
        stretchers = [make_part("stretcher", W - 2 * leg_w, s_t, leg_d / 2, CF.x_pos, s_y, CF.z_pos + sz * (D - leg_d) / 2) for sz in (-1, 1)]
        stretchers += [make_part("stretcher", leg_w / 2, s_t, D - 2 * leg_d, CF.x_pos + sx * (W - leg_w) / 2, s_y, CF.z_pos) for sx in (-1, 1)]
    elif stretcher_style == "h":
        stretchers = [make_part("stretcher", leg_w / 2, s_t, D - 2 * leg_d, CF.x_pos + sx * (W - leg_w) / 2, s_y, CF.z_pos) for sx in (-1, 1)]
        stretchers.append(make_part("stretcher", W - 1.5 * leg_w, s_t, leg_d / 2, CF.x_pos, s_y, CF.z_pos))
    return legs + aprons + stretchers
