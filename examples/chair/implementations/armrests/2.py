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
    w = arm_width * CF.width
    y_lo = CF.y_pos - CF.height / 2
    y_hi = CF.y_pos + CF.height / 2
    z_lo = CF.z_pos - CF.depth / 2
    z_hi = CF.z_pos + CF.depth / 2
    n_supports = {"solid": 0, "post": 1, "two_post": 2}[style]
    rest_t = CF.height if n_supports == 0 else rest_height * CF.height
    sd = support_depth * CF.depth
    parts = []
    for sign in (-1, 1):
        xc = CF.x_pos + sign * (CF.width / 2 - w / 2)
        parts.append(make_part("arm_rest" if n_supports else "arm", w, rest_t, CF.depth, xc, y_hi - rest_t / 2, CF.z_pos))
        support_zs = [z_hi - sd / 2, z_lo + sd / 2][:n_supports]
        for z in support_zs:
            parts.append(make_part("arm_support", 0.6 * w, CF.height - rest_t, sd, xc, y_lo + (CF.height - rest_t) / 2, z))
    return parts
