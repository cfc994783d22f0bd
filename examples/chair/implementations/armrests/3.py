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
    arm_w = arm_width * CF.width
    rest_h = rest_height * CF.height
    sup_d = support_depth * CF.depth
    sup_h = CF.height - rest_h
    parts = []
    for i in range(2):
        # mirror the arm: i = 0 is the left arm, i = 1 the right one
        x = CF.x_pos - (CF.width / 2 - arm_w / 2)
        if style == "solid":
            parts.append(make_part(f"arm_{i}", arm_w, CF.height, CF.depth, x, CF.y_pos, CF.z_pos))
        else:
            parts.append(make_part(f"arm_rest_{i}", arm_w, rest_h, CF.depth, x, CF.y_pos + CF.height / 2 - rest_h / 2, CF.z_pos))
            parts.append(make_part(f"arm_front_support_{i}", arm_w * 0.6, sup_h, sup_d, x,
                                   CF.y_pos - CF.height / 2 + sup_h / 2, CF.z_pos + CF.depth / 2 - sup_d / 2))
            if style == "two_post":
                parts.append(make_part(f"arm_back_support_{i}", arm_w * 0.6, sup_h, sup_d, x,
                                       CF.y_pos - CF.height / 2 + sup_h / 2, CF.z_pos - CF.depth / 2 + sup_d / 2))
    return parts
