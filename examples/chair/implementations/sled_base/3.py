from typing import List


def sled_base(CF: CoordFrame, runner_height: float = 0.1, rail_width: float = 0.08,
              upright_depth: float = 0.1, upright_style: str = "front_back",
              has_top_rails: bool = False) -> List[Part]:
    """
    Description: A sled (runner) base: two floor runners along z at the left and right sides of the frame, joined to the seat by vertical uprights rising from each runner, optionally capped by a top rail along z on each side.
    Parts:
        runners: two bars along z lying on the bottom of the frame, flush with its left and right sides and as deep as the frame.
        uprights: vertical bars standing on the runners, either at the front and back end of each runner ("front_back", four) or one in the middle of each runner ("single", two).
        top_rails: optional bars along z across the top of the frame above the runners (two).
        Valid options: [2 + (4 if upright_style == "front_back" else 2) + (2 if has_top_rails else 0)]
    Parameters:
        runner_height (float): height of the runners (and of the top rails) as a fraction of the frame height, range [0.03, 0.3].
        rail_width (float): width along x of the runners, uprights and top rails as a fraction of the frame width, range [0.03, 0.3].
        upright_depth (float): depth along z of each upright as a fraction of the frame depth, range [0.03, 0.4].
        upright_style (str): where the uprights stand, one of "front_back", "single".
        has_top_rails (bool): adds a rail along z on top of the uprights on each side.
    """
    rw = rail_width * CF.width
    rh = runner_height * CF.height
    # uprights are simple square posts the same size as the runner section
    post_d = 0.1 * CF.depth
    y_bottom = CF.y_pos - CF.height / 2
    y_top = CF.y_pos + CF.height / 2
    post_top = y_top - rh if has_top_rails else y_top
    parts = []
    for x in [CF.x_pos - CF.width / 2 + rw / 2, CF.x_pos + CF.width / 2 - rw / 2]:
        parts.append(make_part("runner", rw, rh, CF.depth, x, y_bottom + rh / 2, CF.z_pos))
        if upright_style == "front_back":
            zs = [CF.z_pos - CF.depth / 2 + post_d / 2, CF.z_pos + CF.depth / 2 - post_d / 2]
        else:
            zs = [CF.z_pos]
        for z in zs:
            parts.append(make_part("upright", rw, post_top - y_bottom - rh, post_d, x,
                                   (post_top + y_bottom + rh) / 2, z))
        if has_top_rails:
            parts.append(make_part("top_rail", rw, rh, CF.depth, x, y_top - rh / 2, CF.z_pos))
    return parts
