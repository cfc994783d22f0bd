# corpus: spindle chair back, symmetric range(-half, half + 1) placement, f"{x:+.3f}" names; BUG: raises AssertionError when num_spindles is even (e.g. default + 1 = 6)
# expect: ok
from typing import List


def spindle_back(CF: CoordFrame, num_spindles: int = 5, spindle_width: float = 0.04,
                 crest_height: float = 0.2, post_width: float = 0.07) -> List[Part]:
    """
    Description: A Windsor-style spindle back: two posts, a crest rail on top and a bottom rail,
        with thin spindles between the rails placed symmetrically about the centre line.
    Parts:
        posts: left and right posts.
        rails: the crest rail and the bottom rail.
        spindles: thin vertical spindles between the rails.
        Valid options: [num_spindles + 4]
    Parameters:
        num_spindles (int): number of spindles, range [3, 9].
        spindle_width (float): spindle width as a fraction of the frame width, range [0.01, 0.08].
        crest_height (float): crest rail height as a fraction of the frame height, range [0.08, 0.35].
        post_width (float): post width as a fraction of the frame width, range [0.04, 0.15].
    """
    assert num_spindles % 2 == 1, "spindle count must be odd so that one spindle sits on the centre line"
    pw = CF.width * post_width
    ch = CF.height * crest_height
    bh = ch * 0.5
    sw = CF.width * spindle_width
    inner = CF.width - 2 * pw
    top = CF.y_pos + CF.height / 2
    bottom = CF.y_pos - CF.height / 2

    parts = []
    for sign in (-1, 1):
        parts.append(make_part("post", pw, CF.height, CF.depth, CF.x_pos + sign * (CF.width - pw) / 2, CF.y_pos, CF.z_pos))
    parts.append(make_part("crest_rail", inner, ch, CF.depth, CF.x_pos, top - ch / 2, CF.z_pos))
    parts.append(make_part("bottom_rail", inner, bh, CF.depth * 0.7, CF.x_pos, bottom + bh / 2, CF.z_pos))

    half = num_spindles // 2
    pitch = inner / (num_spindles + 1)
    spindle_h = CF.height - ch - bh
    y = bottom + bh + spindle_h / 2
    for k in range(-half, half + 1):
        x = CF.x_pos + k * pitch
        parts.append(make_part(f"spindle_{x:+.3f}", sw, spindle_h, sw, x, y, CF.z_pos))
    return parts
