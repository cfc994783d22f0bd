# corpus: picket fence section; BUG: raises TypeError (range of a float) when picket_spacing shrinks (x0.7): max(2, 1.0 // s) returns the int 2 on a tie with 2.0 but the float 3.0 otherwise
# expect: ok
from typing import List


def picket_fence(CF: CoordFrame, picket_spacing: float = 0.45, post_width: float = 0.08,
                 rail_height: float = 0.06, picket_width: float = 0.5) -> List[Part]:
    """
    Description: One section of picket fence: a post at each end, a top and a bottom rail
        between the posts, and pickets nailed to the front of the rails, one per spacing
        step across the section.
    Parts:
        posts: left and right posts.
        rails: top and bottom rails.
        pickets: the pickets, at least two.
        Valid options: [6, 7, 8, 9, 10, 11, 12, 13, 14]
    Parameters:
        picket_spacing (float): distance between pickets as a fraction of the section width, range [0.1, 0.5].
        post_width (float): post width as a fraction of the section width, range [0.03, 0.15].
        rail_height (float): rail height as a fraction of the section height, range [0.03, 0.12].
        picket_width (float): picket width as a fraction of the spacing, range [0.2, 0.8].
    """
    pw = CF.width * post_width
    floor = CF.y_pos - CF.height / 2
    top = CF.y_pos + CF.height / 2
    rh = CF.height * rail_height
    rail_d = CF.depth * 0.3
    back = CF.z_pos - CF.depth / 2
    parts = [
        make_part("left_post", pw, CF.height, CF.depth, CF.x_pos - (CF.width - pw) / 2, CF.y_pos, CF.z_pos),
        make_part("right_post", pw, CF.height, CF.depth, CF.x_pos + (CF.width - pw) / 2, CF.y_pos, CF.z_pos),
    ]
    rail_z = back + CF.depth * 0.2 + rail_d / 2
    for name, y in (("bottom_rail", floor + CF.height * 0.2), ("top_rail", top - CF.height * 0.2)):
        parts.append(make_part(name, CF.width - 2 * pw, rh, rail_d, CF.x_pos, y, rail_z))
    n = max(2, 1.0 // picket_spacing)
    inner = CF.width - 2 * pw
    step = inner / n
    picket_w = step * picket_width
    picket_h = CF.height * 0.92
    picket_d = CF.depth * 0.15
    z = rail_z + rail_d / 2 + picket_d / 2
    for i in range(n):
        x = CF.x_pos - inner / 2 + step * (i + 0.5)
        parts.append(make_part(f"picket_{i}", picket_w, picket_h, picket_d, x, floor + CF.height * 0.05 + picket_h / 2, z))
    return parts
