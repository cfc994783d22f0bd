# No parameter has a default (LLM interfaces often have none): the function is probed with
# values from its doc-string, and the division by zero on every call is found at its line.
# expect: SD506 17:9
# expect-warning: SD306 8:26
from typing import List


def legs(CF: CoordFrame, leg_width: float) -> List[Part]:
    """
    Description: Two legs.
    Parts:
        legs: two legs.
        Valid options: [2]
    Parameters:
        leg_width (float): side of a leg as a share of the width, range [0.1, 0.4].
    """
    w = CF.width * leg_width / (leg_width - leg_width)
    return [make_part("l", w, CF.height, CF.depth, CF.x_pos - CF.width / 2 + w / 2, CF.y_pos, CF.z_pos),
            make_part("r", w, CF.height, CF.depth, CF.x_pos + CF.width / 2 - w / 2, CF.y_pos, CF.z_pos)]
