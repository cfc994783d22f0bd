# benign: a full doc-string schema with parameter-dependent Valid options
# expect: ok
# class: benign
# call: slat_back
# args: {"num_slats": 5, "style": "round"}
from typing import List


def slat_back(CF: CoordFrame, num_slats: int = 3, slat_ratio: float = 0.3, style: str = "flat",
              has_top: bool = True) -> List[Part]:
    """
    Description: Vertical slats between two posts, with an optional top rail.
    Parts:
        posts: two posts at the sides.
        slats: evenly spaced vertical slats.
        Valid options: [num_slats + 2 + (1 if has_top else 0)]
    Parameters:
        num_slats (int): number of slats, range [1, 8].
        slat_ratio (float): slat width as a fraction of the spacing, range [0.1, 0.9].
        style (str): slat profile, one of "flat", "round".
        has_top (bool): adds a top rail.
    """
    post_w = CF.width * 0.08
    parts = [make_part("post", post_w, CF.height, CF.depth, CF.x_pos + sx * (CF.width - post_w) / 2, CF.y_pos, CF.z_pos)
             for sx in (-1, 1)]
    inner = CF.width - 2 * post_w
    step = inner / num_slats
    depth = CF.depth * (0.5 if style == "round" else 1.0)
    for i in range(num_slats):
        x = CF.x_pos - inner / 2 + step * (i + 0.5)
        parts.append(make_part("slat", step * slat_ratio, CF.height * 0.8, depth, x, CF.y_pos, CF.z_pos))
    if has_top:
        parts.append(make_part("top", inner, CF.height * 0.1, CF.depth, CF.x_pos, CF.y_pos + CF.height * 0.45, CF.z_pos))
    return parts
