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
    foot_h = CF.height * foot_height
    post_w = CF.width * upright_width
    post_d = CF.depth * upright_depth
    y_bot = CF.y_pos - CF.height / 2
    y_top = CF.y_pos + CF.height / 2
    cap = foot_h if has_top_bearers else 0.0
    post_h = CF.height - foot_h - cap
    post_y = y_bot + foot_h + post_h / 2
    xs = [CF.x_pos - (CF.width - post_w) / 2, CF.x_pos + (CF.width - post_w) / 2]
    if upright_style == "double":
        zs = [CF.z_pos - (CF.depth - post_d) / 2, CF.z_pos + (CF.depth - post_d) / 2]
    elif upright_style == "single":
        zs = [CF.z_pos]
    else:
        raise ValueError(f"bad upright_style {upright_style}")

    feet = [make_part("base_runner", post_w, foot_h, CF.depth, x, y_bot + foot_h / 2, CF.z_pos) for x in xs]
    legs = [make_part("leg", post_w, post_h, post_d, x, post_y, z) for x in xs for z in zs]
    bearers = [make_part("top_bearer", post_w, cap, CF.depth, x, y_top - cap / 2, CF.z_pos) for x in xs] if has_top_bearers else []
    extra = []
    if has_stretcher:
        extra.append(make_part("stretcher", CF.width - 2 * post_w, foot_h, post_d / 2, CF.x_pos, y_top - foot_h / 2, CF.z_pos))
    return feet + legs + bearers + extra
