from typing import List


def _one_arm(x: float, CF: CoordFrame, aw: float, style: str, rest_height: float, support_depth: float) -> List[Part]:
    if style == "solid":
        return [make_part("arm", aw, CF.height, CF.depth, x, CF.y_pos, CF.z_pos)]
    rest_h = CF.height * rest_height
    sup_d = CF.depth * support_depth
    sup_h = CF.height - rest_h
    y_sup = CF.y_pos - CF.height / 2 + sup_h / 2
    arm = [make_part("arm_rest", aw, rest_h, CF.depth, x, CF.y_pos + CF.height / 2 - rest_h / 2, CF.z_pos)]
    z_positions = [CF.z_pos + (CF.depth - sup_d) / 2]
    if style == "two_post":
        z_positions.append(CF.z_pos - (CF.depth - sup_d) / 2)
    for z in z_positions:
        arm.append(make_part("arm_support", aw * 0.6, sup_h, sup_d, x, y_sup, z))
    return arm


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
    if style not in ("solid", "post", "two_post"):
        raise ValueError("style must be solid, post or two_post")
    aw = CF.width * arm_width
    offset = (CF.width - aw) / 2
    left = _one_arm(CF.x_pos - offset, CF, aw, style, rest_height, support_depth)
    right = _one_arm(CF.x_pos + offset, CF, aw, style, rest_height, support_depth)
    return left + right
