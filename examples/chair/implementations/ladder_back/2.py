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
    post_w = post_width * CF.width
    rung_h = rung_height * CF.height
    y_min = CF.y_pos - CF.height / 2 + bottom_gap * CF.height
    y_max = CF.y_pos + CF.height / 2
    # centres of the rungs from the top down to the lowest one
    step = (y_max - y_min - rung_h) / (num_rungs - 1)
    rung_centres = [y_max - rung_h / 2 - k * step for k in range(num_rungs)]
    parts = []
    for name, x in [("left_post", CF.x_pos - CF.width / 2 + post_w / 2), ("right_post", CF.x_pos + CF.width / 2 - post_w / 2)]:
        parts.append(make_part(name, post_w, CF.height, CF.depth, x, CF.y_pos, CF.z_pos))
    for k, y in enumerate(rung_centres):
        parts.append(make_part(f"rung_{k}", CF.width - 2 * post_w, rung_h, rung_depth * CF.depth, CF.x_pos, y, CF.z_pos))
    return parts
