# corpus: trestle table: helper def returning a tuple, tuple unpacking of its result, % with a negative left operand choosing sides, -i // 2 floor division, stacked stretchers
# expect: ok
from typing import List, Tuple


def _trestle_sizes(CF: CoordFrame, foot_height: float, post_width: float) -> Tuple[float, float, float]:
    foot_h = CF.height * foot_height
    cleat_h = foot_h * 0.8
    post_w = CF.width * post_width
    return foot_h, cleat_h, post_w


def trestle_base(CF: CoordFrame, foot_height: float = 0.1, post_width: float = 0.08,
                 end_inset: float = 0.05, num_stretchers: int = 1) -> List[Part]:
    """
    Description: A trestle table base: at each end a foot on the floor running front to back,
        a central upright post and a cleat under the top, with one or two stretchers joining
        the two posts.
    Parts:
        feet: one foot per trestle end.
        posts: one upright per trestle end.
        cleats: one top cleat per trestle end.
        stretchers: horizontal stretchers between the posts.
        Valid options: [6 + num_stretchers]
    Parameters:
        foot_height (float): foot height as a fraction of the frame height, range [0.04, 0.2].
        post_width (float): post width as a fraction of the frame width, range [0.03, 0.15].
        end_inset (float): how far the trestle ends sit in from the frame ends, as a fraction of the frame width, range [0.0, 0.2].
        num_stretchers (int): number of stretchers between the posts, range [1, 2].
    """
    foot_h, cleat_h, post_w = _trestle_sizes(CF, foot_height, post_width)
    # the feet are the widest members; they define the ends of the frame
    foot_w = post_w * 1.6
    inset = CF.width * end_inset
    floor = CF.y_pos - CF.height / 2
    top = CF.y_pos + CF.height / 2
    post_h = CF.height - foot_h - cleat_h
    post_d = CF.depth * 0.15
    signs = [-1, 1]
    parts = []
    for i in range(2):
        sign = signs[(i - 1) % 2]  # (-1) % 2 == 1: the right end comes first
        x_foot = CF.x_pos + sign * (CF.width / 2 - foot_w / 2)
        x_post = x_foot - sign * inset * 0.5 if inset < foot_w else x_foot
        parts.append(make_part(f"foot_{i}", foot_w, foot_h, CF.depth, x_foot, floor + foot_h / 2, CF.z_pos))
        parts.append(make_part(f"post_{i}", post_w, post_h, post_d, x_post, floor + foot_h + post_h / 2, CF.z_pos))
        parts.append(make_part(f"cleat_{i}", foot_w, cleat_h, CF.depth * 0.8, x_foot, top - cleat_h / 2, CF.z_pos))
    span = abs(parts[1].x_pos - parts[4].x_pos) - post_w
    mid_y = floor + foot_h + post_h * 0.45
    for j in range(num_stretchers):
        # j = 0 sits in the middle; j = 1 goes one step up: -(-1) // 2 == 0, -1 // 2 == -1
        step = -(-j // 2) if j % 2 == 0 else -j // 2
        y = mid_y - step * post_h * 0.3
        parts.append(make_part(f"stretcher_{j}", span, post_w * 0.8, post_d * 0.6, CF.x_pos, y, CF.z_pos))
    return parts
