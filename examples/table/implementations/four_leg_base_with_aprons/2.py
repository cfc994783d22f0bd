from typing import List


def _box(name: str, x0: float, x1: float, y0: float, y1: float, z0: float, z1: float) -> Part:
    return make_part(name, x1 - x0, y1 - y0, z1 - z0, (x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2)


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
    x0, x1 = CF.x_pos - CF.width / 2, CF.x_pos + CF.width / 2
    y0, y1 = CF.y_pos - CF.height / 2, CF.y_pos + CF.height / 2
    z0, z1 = CF.z_pos - CF.depth / 2, CF.z_pos + CF.depth / 2
    lw = CF.width * leg_width
    ld = CF.depth * leg_depth
    parts = [_box(f"leg_{i}", xa, xb, y0, y1, za, zb)
             for i, (xa, xb, za, zb) in enumerate([(x0, x0 + lw, z0, z0 + ld), (x1 - lw, x1, z0, z0 + ld),
                                                    (x0, x0 + lw, z1 - ld, z1), (x1 - lw, x1, z1 - ld, z1)])]

    # centre lines of the legs; rails are half a leg thick and sit on them
    cx_l, cx_r = x0 + lw / 2, x1 - lw / 2
    cz_b, cz_f = z0 + ld / 2, z1 - ld / 2

    def rails(tag: str, ya: float, yb: float, sides_only: bool) -> List[Part]:
        out = [_box(f"{tag}_left", cx_l - lw / 4, cx_l + lw / 4, ya, yb, z0 + ld, z1 - ld),
               _box(f"{tag}_right", cx_r - lw / 4, cx_r + lw / 4, ya, yb, z0 + ld, z1 - ld)]
        if sides_only:
            out.append(_box(f"{tag}_cross", cx_l + lw / 4, cx_r - lw / 4, ya, yb, CF.z_pos - ld / 4, CF.z_pos + ld / 4))
        else:
            out.append(_box(f"{tag}_back", x0 + lw, x1 - lw, ya, yb, cz_b - ld / 4, cz_b + ld / 4))
            out.append(_box(f"{tag}_front", x0 + lw, x1 - lw, ya, yb, cz_f - ld / 4, cz_f + ld / 4))
        return out

    parts += rails("apron", y1 - apron_height * CF.height, y1, False)
    if stretcher_style != "none":
        yc = y0 + stretcher_height * CF.height
        half_t = 0.02 * CF.height
        parts += rails("stretcher", yc - half_t, yc + half_t, stretcher_style == "h")
    return parts
