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
    pw = post_width * CF.width
    rh = rung_height * CF.height
    rd = rung_depth * CF.depth
    top = CF.y_pos + CF.height / 2
    span = CF.height * (1.0 - bottom_gap)   # height band that holds the rungs
    pitch = (span - rh) / (num_rungs - 1) if num_rungs > 1 else 0.0

    parts = [
        make_part("post_left", pw, CF.height, CF.depth, CF.x_pos - CF.width / 2 + pw / 2, CF.y_pos, CF.z_pos),
        make_part("post_right", pw, CF.height, CF.depth, CF.x_pos + CF.width / 2 - pw / 2, CF.y_pos, CF.z_pos),
    ]
    inner_w = CF.width - 2 * pw
    for i in range(num_rungs):
        y = top - rh / 2 - i * pitch
        parts.append(make_part(f"rung_{i}", inner_w, rh, rd, CF.x_pos, y, CF.z_pos))
    return parts
