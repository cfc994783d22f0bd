from typing import List


def armrests(CF: CoordFrame, arm_width: float = 0.15, style: str = "post",
             rest_height: float = 0.2, support_depth: float = 0.12) -> List[Part]:
    """
    Description: A pair of mirror-symmetric armrests at the left and right sides of the frame: either solid arm blocks (as on sofas and club chairs) or horizontal arm rests carried by vertical supports.
    Parts:
        arms: on each side either one solid block as tall and deep as the frame ("solid"), or a rest along z at the top of the frame with one support under its front end ("post") or supports under both ends ("two_post"); supports are narrower than the rest and stand on the bottom of the frame.
        Valid options: [2, 4, 6]
    Parameters:
        arm_width (float): width of each arm as a fraction of the frame width, range [0.05, 0.45].
        style (str): arm construction, one of "solid", "post", "two_post".
        rest_height (float): thickness of the horizontal rests as a fraction of the frame height, range [0.05, 0.5].
        support_depth (float): depth of each vertical support as a fraction of the frame depth, range [0.03, 0.4].
    """
    aw = arm_width * CF.width
    left_x = CF.x_pos - CF.width / 2 + aw / 2
    right_x = CF.x_pos + CF.width / 2 - aw / 2
    parts = []
    for side, x in [("left", left_x), ("right", right_x)]:
        if style == "solid":
            parts.append(make_part(f"arm_{side}", aw, CF.height, CF.depth, x, CF.y_pos, CF.z_pos))
            continue
        rh = rest_height * CF.height
        sd = support_depth * CF.depth
        top = CF.y_pos + CF.height / 2
        support_h = CF.height - rh
        support_y = CF.y_pos - CF.height / 2 + support_h / 2
        parts.append(make_part(f"arm_rest_{side}", aw, rh, CF.depth, x, top - rh / 2, CF.z_pos))
        parts.append(make_part(f"arm_support_front_{side}", 0.6 * aw, support_h, sd, x, support_y,
                               CF.z_pos + CF.depth / 2 - sd / 2))
        if style == "two_post":
            parts.append(make_part(f"arm_support_back_{side}", 0.6 * aw, support_h, sd, x, support_y,
                                   CF.z_pos - CF.depth / 2 + sd / 2))
    return parts
