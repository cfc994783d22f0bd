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
    post_w = CF.width * post_width
    rung_h = CF.height * rung_height
    rung_d = CF.depth * rung_depth
    y_top = CF.y_pos + CF.height / 2
    y_low = CF.y_pos - CF.height / 2 + bottom_gap * CF.height

    posts = [make_part("back_post", post_w, CF.height, CF.depth, CF.x_pos + s * (CF.width - post_w) / 2, CF.y_pos, CF.z_pos)
             for s in [-1, 1]]

    # Rungs are evenly distributed between the bottom gap and the top of the back
    spacing = (y_top - y_low - rung_h) / max(num_rungs - 1, 1)
    rungs = []
    for i in range(num_rungs - 1):
        rungs.append(make_part(f"rung_{i + 1}", CF.width - 2 * post_w, rung_h, rung_d,
                               CF.x_pos, y_top - rung_h / 2 - i * spacing, CF.z_pos))
    return posts + rungs
