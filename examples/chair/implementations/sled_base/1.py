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
    w = CF.width
    h = CF.height
    d = CF.depth
    runner_h = h * runner_height
    rail_w = w * rail_width
    post_d = d * upright_depth
    y_min = CF.y_pos - h / 2

    side_xs = [CF.x_pos - (w - rail_w) / 2, CF.x_pos + (w - rail_w) / 2]

    runners = [make_part("runner", rail_w, runner_h, d, x, y_min + runner_h / 2, CF.z_pos) for x in side_xs]

    rail_h = runner_h if has_top_rails else 0.0
    post_h = h - runner_h - rail_h
    post_y = y_min + runner_h + post_h / 2
    if upright_style == "single":
        post_zs = [CF.z_pos]
    elif upright_style == "front_back":
        post_zs = [CF.z_pos + (d - post_d) / 2, CF.z_pos - (d - post_d) / 2]
    else:
        raise ValueError("upright_style must be 'front_back' or 'single'")
    uprights = [make_part("upright", rail_w, post_h, post_d, x, post_y, z) for x in side_xs for z in post_zs]

    top_rails = []
    if has_top_rails:
        top_rails = [make_part("top_rail", rail_w, rail_h, d, x, CF.y_pos + h / 2 - rail_h / 2, CF.z_pos) for x in side_xs]
    return runners + uprights + top_rails
