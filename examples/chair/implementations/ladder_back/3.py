from typing import List


def ladder_back(CF: CoordFrame, num_rungs: int = 3, post_width: float = 0.1,
                rung_height: float = 0.06, rung_depth: float = 0.6,
                bottom_gap: float = 0.3) -> List[Part]:
    """
    Description: A ladder back: two vertical back posts at the left and right sides of the frame, as tall and as deep as the frame, with horizontal rungs between them; the top rung is flush with the top of the posts and the rungs are evenly spaced down to a gap above the bottom of the frame.
    Parts:
        posts: two vertical posts flush with the left and right sides of the frame.
        rungs: num_rungs horizontal bars along x spanning between the inner faces of the posts, centred in depth.
        Valid options: [num_rungs + 2]
    Parameters:
        num_rungs (int): number of horizontal rungs, range [1, 8].
        post_width (float): width of each post as a fraction of the frame width, range [0.03, 0.25].
        rung_height (float): height of each rung as a fraction of the frame height, range [0.01, 0.15].
        rung_depth (float): depth of each rung as a fraction of the frame depth, range [0.2, 1.0].
        bottom_gap (float): empty height below the lowest rung as a fraction of the frame height, range [0.0, 0.6].
    """
    if num_rungs < 1:
        raise ValueError("a ladder back needs at least one rung")
    x0 = CF.x_pos - CF.width / 2
    x1 = CF.x_pos + CF.width / 2
    y1 = CF.y_pos + CF.height / 2
    pw = CF.width * post_width
    rh = CF.height * rung_height
    band = CF.height * (1 - bottom_gap) - rh

    parts = []
    parts.append(make_part("post_0", pw, CF.height, CF.depth, x0 + pw / 2, CF.y_pos, CF.z_pos))
    parts.append(make_part("post_1", pw, CF.height, CF.depth, x1 - pw / 2, CF.y_pos, CF.z_pos))
    for i in range(num_rungs):
        frac = i / (num_rungs - 1) if num_rungs > 1 else 0.0
        yc = y1 - rh / 2 - frac * band
        parts.append(make_part(f"rung_{i}", (x1 - pw) - (x0 + pw), rh, CF.depth * rung_depth, CF.x_pos, yc, CF.z_pos))
    return parts
