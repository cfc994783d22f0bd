# corpus: bed frame: helper def returning List[Part] whose first parameter is not the frame (so it is not a library function), str enum branch, slats spread with a list comprehension over range(), optional mattress, Valid options with four expressions
# expect: ok
from typing import List


def _headboard(style: str, CF: CoordFrame, z: float, thick: float, num_bars: int) -> List[Part]:
    if style == "panel":
        return [make_part("headboard", CF.width, CF.height, thick, CF.x_pos, CF.y_pos, z)]
    post = CF.width * 0.06
    rail = CF.height * 0.12
    top = CF.y_pos + CF.height / 2
    out = [
        make_part("head_post_left", post, CF.height, thick, CF.x_pos - (CF.width - post) / 2, CF.y_pos, z),
        make_part("head_post_right", post, CF.height, thick, CF.x_pos + (CF.width - post) / 2, CF.y_pos, z),
        make_part("head_top_rail", CF.width - 2 * post, rail, thick, CF.x_pos, top - rail / 2, z),
    ]
    inner = CF.width - 2 * post
    bar_h = CF.height * 0.5
    pitch = inner / num_bars
    for i in range(num_bars):
        x = CF.x_pos - inner / 2 + pitch * (i + 0.5)
        out.append(make_part(f"head_bar_{i}", pitch * 0.4, bar_h, thick * 0.6, x, top - rail - bar_h / 2, z))
    return out


def bed_frame(CF: CoordFrame, headboard_style: str = "bars", num_slats: int = 8,
              footboard_height: float = 0.45, rail_height: float = 0.3, has_mattress: bool = True,
              headboard_bars: int = 5) -> List[Part]:
    """
    Description: A bed frame: a headboard at the back as tall as the frame, a lower footboard
        at the front, side rails between them carrying slats, and an optional mattress on the
        slats. The headboard is a solid panel or a frame with vertical bars.
    Parts:
        headboard: one panel, or two posts, a top rail and headboard_bars bars.
        footboard: the footboard.
        rails: left and right side rails.
        slats: num_slats slats across the rails.
        mattress: optional mattress.
        Valid options: [4 + num_slats, 5 + num_slats, 6 + num_slats + headboard_bars, 7 + num_slats + headboard_bars]
    Parameters:
        headboard_style (str): the headboard, one of "panel", "bars".
        num_slats (int): number of slats, range [4, 16].
        footboard_height (float): footboard height as a fraction of the frame height, range [0.2, 0.7].
        rail_height (float): height of the top of the side rails as a fraction of the frame height, range [0.15, 0.4].
        has_mattress (bool): puts a mattress on the slats.
        headboard_bars (int): bars in a barred headboard, range [2, 9].
    """
    if headboard_style not in ("panel", "bars"):
        raise ValueError(f"unknown headboard style '{headboard_style}'")
    bt = CF.depth * 0.04
    back = CF.z_pos - CF.depth / 2
    front = CF.z_pos + CF.depth / 2
    floor = CF.y_pos - CF.height / 2
    parts = _headboard(headboard_style, CF, back + bt / 2, bt, headboard_bars)
    fh = CF.height * footboard_height
    parts.append(make_part("footboard", CF.width, fh, bt, CF.x_pos, floor + fh / 2, front - bt / 2))
    rh = CF.height * 0.08
    rail_top = floor + CF.height * rail_height
    rt = CF.width * 0.04
    span = CF.depth - 2 * bt
    for sign in (-1, 1):
        parts.append(make_part("side_rail", rt, rh, span, CF.x_pos + sign * (CF.width - rt) / 2, rail_top - rh / 2, CF.z_pos))
    slat_t = rh * 0.25
    pitch = span / num_slats
    zs = [back + bt + pitch * (k + 0.5) for k in range(num_slats)]
    parts.extend([make_part(f"slat_{k:02d}", CF.width - 2 * rt, slat_t, pitch * 0.6, CF.x_pos, rail_top - slat_t / 2, z)
                  for k, z in enumerate(zs)])
    if has_mattress:
        mh = min(CF.height * 0.2, CF.height - (rail_top - floor))
        parts.append(make_part("mattress", CF.width - 2 * rt, mh, span, CF.x_pos, rail_top + mh / 2, CF.z_pos))
    return parts
