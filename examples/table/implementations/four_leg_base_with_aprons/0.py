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
    lw = leg_width * CF.width
    ld = leg_depth * CF.depth
    ah = apron_height * CF.height
    x_l = CF.x_pos - CF.width / 2 + lw / 2
    x_r = CF.x_pos + CF.width / 2 - lw / 2
    z_b = CF.z_pos - CF.depth / 2 + ld / 2
    z_f = CF.z_pos + CF.depth / 2 - ld / 2
    top = CF.y_pos + CF.height / 2
    inner_w = CF.width - 2 * lw
    inner_d = CF.depth - 2 * ld

    parts = []
    for zname, z in [("back", z_b), ("front", z_f)]:
        for xname, x in [("left", x_l), ("right", x_r)]:
            parts.append(make_part(f"leg_{zname}_{xname}", lw, CF.height, ld, x, CF.y_pos, z))

    def ring(prefix: str, y: float, h: float) -> List[Part]:
        return [
            make_part(f"{prefix}_back", inner_w, h, 0.5 * ld, CF.x_pos, y, z_b),
            make_part(f"{prefix}_front", inner_w, h, 0.5 * ld, CF.x_pos, y, z_f),
            make_part(f"{prefix}_left", 0.5 * lw, h, inner_d, x_l, y, CF.z_pos),
            make_part(f"{prefix}_right", 0.5 * lw, h, inner_d, x_r, y, CF.z_pos),
        ]

    parts += ring("apron", top - ah / 2, ah)
    st = 0.04 * CF.height
    sy = CF.y_pos - CF.height / 2 + stretcher_height * CF.height
    if stretcher_style == "box":
        parts += ring("stretcher", sy, st)
    elif stretcher_style == "h":
        parts.append(make_part("stretcher_left", 0.5 * lw, st, inner_d, x_l, sy, CF.z_pos))
        parts.append(make_part("stretcher_right", 0.5 * lw, st, inner_d, x_r, sy, CF.z_pos))
        parts.append(make_part("stretcher_middle", inner_w + 0.5 * lw, st, 0.5 * ld, CF.x_pos, sy, CF.z_pos))
    return parts
