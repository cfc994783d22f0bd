# corpus: slatted chair back: list comprehension of slat centres, zip loop, sum() over a generator, clamping with an if, ternary in Valid options
# expect: ok
from typing import List


def slatted_back(CF: CoordFrame, num_slats: int = 5, slat_width: float = 0.08,
                 rail_height: float = 0.15, post_width: float = 0.08,
                 has_bottom_rail: bool = True) -> List[Part]:
    """
    Description: A slatted chair back: two side posts, a top rail and an optional bottom rail,
        with vertical slats between the rails spread evenly across the width.
    Parts:
        posts: left and right posts as tall as the frame.
        rails: a top rail and optionally a bottom rail between the posts.
        slats: vertical slats between the rails.
        Valid options: [num_slats + 3 + (1 if has_bottom_rail else 0)]
    Parameters:
        num_slats (int): number of vertical slats, range [2, 9].
        slat_width (float): slat width as a fraction of the frame width, range [0.02, 0.15].
        rail_height (float): rail height as a fraction of the frame height, range [0.05, 0.3].
        post_width (float): post width as a fraction of the frame width, range [0.04, 0.2].
        has_bottom_rail (bool): closes the slats with a rail at the bottom.
    """
    pw = CF.width * post_width
    rh = CF.height * rail_height
    left = CF.x_pos - CF.width / 2
    top = CF.y_pos + CF.height / 2
    bottom = CF.y_pos - CF.height / 2
    inner = CF.width - 2 * pw

    sw = CF.width * slat_width
    gap = (inner - num_slats * sw) / (num_slats + 1)
    if gap < 0:
        # slats would not fit: make slats and gaps the same size instead
        sw = inner / (2 * num_slats + 1)
        gap = sw
    xs = [left + pw + gap + sw / 2 + i * (sw + gap) for i in range(num_slats)]

    parts = [
        make_part("left_post", pw, CF.height, CF.depth, left + pw / 2, CF.y_pos, CF.z_pos),
        make_part("right_post", pw, CF.height, CF.depth, left + CF.width - pw / 2, CF.y_pos, CF.z_pos),
        make_part("top_rail", inner, rh, CF.depth * 0.8, CF.x_pos, top - rh / 2, CF.z_pos),
    ]
    slat_top = top - rh
    slat_bottom = bottom + rh if has_bottom_rail else bottom + CF.height * 0.1
    if has_bottom_rail:
        parts.append(make_part("bottom_rail", inner, rh, CF.depth * 0.8, CF.x_pos, bottom + rh / 2, CF.z_pos))
    slat_h = slat_top - slat_bottom
    names = [f"slat_{i:02d}" for i in range(1, num_slats + 1)]
    for name, x in zip(names, xs):
        parts.append(make_part(name, sw, slat_h, CF.depth * 0.4, x, slat_bottom + slat_h / 2, CF.z_pos))
    covered = sum(p.width for p in parts[-num_slats:]) + (num_slats + 1) * gap
    assert abs(covered - inner) < 1e-6
    return parts
