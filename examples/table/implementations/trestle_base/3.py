from typing import List


def _trestle(name: str, x: float, CF: CoordFrame, uw: float, ud: float, fh: float, style: str,
             bearer: bool) -> List[Part]:
    y0 = CF.y_pos - CF.height / 2
    y1 = CF.y_pos + CF.height / 2
    post_top = y1 - fh if bearer else y1
    post_h = post_top - (y0 + fh)
    out = [make_part(f"{name}_foot", uw, fh, CF.depth, x, y0 + fh / 2, CF.z_pos)]
    offsets = [0.0] if style == "single" else [-(CF.depth - ud) / 2, (CF.depth - ud) / 2]
    for k, dz in enumerate(offsets):
        out.append(make_part(f"{name}_upright_{k}", uw, post_h, ud, x, y0 + fh + post_h / 2, CF.z_pos + dz))
    if bearer:
        out.append(make_part(f"{name}_bearer", uw, fh, CF.depth, x, y1 - fh / 2, CF.z_pos))
    return out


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
    uw = upright_width * CF.width
    ud = upright_depth * CF.depth
    fh = foot_height * CF.height
    half = (CF.width - uw) / 2
    parts = _trestle("left", CF.x_pos - half, CF, uw, ud, fh, upright_style, has_top_bearers)
    parts += _trestle("right", CF.x_pos + half, CF, uw, ud, fh, upright_style, has_top_bearers)
    if has_stretcher:
        parts.append(make_part("stretcher", 2 * half - uw, fh, 0.5 * ud, CF.x_pos, CF.y_pos + CF.height / 2 - fh / 2, CF.z_pos))
    return parts
