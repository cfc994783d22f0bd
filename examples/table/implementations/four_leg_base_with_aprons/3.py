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
    if stretcher_style not in ("none", "box", "h"):
        raise ValueError("stretcher_style must be none, box or h")
    leg_w = leg_width * CF.width
    leg_d = leg_depth * CF.depth
    dx = (CF.width - leg_w) / 2
    dz = (CF.depth - leg_d) / 2
    corner_names = {(-1, -1): "back_left", (1, -1): "back_right", (-1, 1): "front_left", (1, 1): "front_right"}
    parts = [make_part(f"leg_{name}", leg_w, CF.height, leg_d, CF.x_pos + sx * dx, CF.y_pos, CF.z_pos + sz * dz)
             for (sx, sz), name in corner_names.items()]

    levels = [("apron", CF.y_pos + CF.height / 2 - apron_height * CF.height / 2, apron_height * CF.height)]
    if stretcher_style == "box":
        levels.append(("stretcher", CF.y_pos - CF.height / 2 + stretcher_height * CF.height, 0.04 * CF.height))
    for tag, y, h in levels:
        for sz, end in [(-1, "back"), (1, "front")]:
            parts.append(make_part(f"{tag}_{end}", CF.width - 2 * leg_w, h, leg_d / 2,
                                   CF.x_pos, y, CF.z_pos + sz * dz))
        for sx, side in [(-1, "left"), (1, "right")]:
            parts.append(make_part(f"{tag}_{side}", leg_w / 2, h, CF.depth - 2 * leg_d,
                                   CF.x_pos + sx * dx, y, CF.z_pos))
    if stretcher_style == "h":
        y = CF.y_pos - CF.height / 2 + stretcher_height * CF.height
        h = 0.04 * CF.height
        for sx in (-1, 1):
            parts.append(make_part("stretcher_side", leg_w / 2, h, CF.depth - 2 * leg_d, CF.x_pos + sx * dx, y, CF.z_pos))
        parts.append(make_part("stretcher_cross", 2 * dx - leg_w / 2, h, leg_d / 2, CF.x_pos, y, CF.z_pos))
    return parts
