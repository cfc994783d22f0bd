from typing import List


def trestle_base(CF: CoordFrame, foot_height: float = 0.08, upright_width: float = 0.08,
                 upright_depth: float = 0.3, upright_style: str = "single",
                 has_top_bearers: bool = True, has_stretcher: bool = True) -> List[Part]:
    """
    Description: A trestle base: at the left and right ends of the frame a foot runner along z on the floor carries one wide upright or a pair of legs, optionally capped by a top bearer along z; an optional stretcher along x joins the two trestles under the top.
    Parts:
        feet: two runners along z on the bottom of the frame, flush with its left and right sides, as deep as the frame.
        uprights: on each foot either one upright centred in depth ("single") or two legs at its front and back ends ("double").
        top_bearers: optional bars along z at the top of the frame above each foot, as deep as the frame.
        stretcher: an optional bar along x at the top of the frame between the inner faces of the uprights, centred in depth.
        Valid options: [2 * (1 + (1 if upright_style == "single" else 2) + (1 if has_top_bearers else 0)) + (1 if has_stretcher else 0)]
    Parameters:
        foot_height (float): height of the feet, top bearers and stretcher as a fraction of the frame height, range [0.03, 0.2].
        upright_width (float): width along x of feet, uprights and bearers as a fraction of the frame width, range [0.02, 0.2].
        upright_depth (float): depth along z of each upright as a fraction of the frame depth, range [0.05, 0.45].
        upright_style (str): uprights per trestle, one of "single", "double".
        has_top_bearers (bool): adds a bearer along z on top of each trestle.
        has_stretcher (bool): adds the stretcher between the trestles.
    """
    legs_per_side = 1 if upright_style == "single" else 2
    uw = CF.width * upright_width
    ud = CF.depth * upright_depth
    fh = CF.height * foot_height
    y0 = CF.y_pos - CF.height / 2
    y1 = CF.y_pos + CF.height / 2
    leg_top = y1 - fh if has_top_bearers else y1
    # spread the legs of each trestle evenly over the runner
    leg_pitch = (CF.depth - ud) / (legs_per_side - 1)
    parts = []
    for x in [CF.x_pos - CF.width / 2 + uw / 2, CF.x_pos + CF.width / 2 - uw / 2]:
        parts.append(make_part("foot", uw, fh, CF.depth, x, y0 + fh / 2, CF.z_pos))
        for j in range(legs_per_side):
            z = CF.z_pos - CF.depth / 2 + ud / 2 + j * leg_pitch
            parts.append(make_part("upright", uw, leg_top - y0 - fh, ud, x, (leg_top + y0 + fh) / 2, z))
        if has_top_bearers:
            parts.append(make_part("bearer", uw, fh, CF.depth, x, y1 - fh / 2, CF.z_pos))
    if has_stretcher:
        parts.append(make_part("stretcher", CF.width - 2 * uw, fh, ud / 2, CF.x_pos, y1 - fh / 2, CF.z_pos))
    return parts
