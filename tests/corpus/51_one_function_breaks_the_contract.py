# corpus: one function returns a single Part (a common LLM slip) and is rejected (SD701); the function that calls it as a helper and the rest of the file load and equal CPython
# expect: warnings
from typing import List


def leg(CF: CoordFrame, thickness: float = 0.1) -> List[Part]:
    """
    Description: One leg filling the frame's height.
    Parts:
        leg: the leg.
        Valid options: [2]
    Parameters:
        thickness (float): leg side as a fraction of the frame width, range [0.05, 0.3].
    """
    side = CF.width * thickness
    return make_part("leg", side, CF.height, side, CF.x_pos, CF.y_pos, CF.z_pos)


def four_legs(CF: CoordFrame, thickness: float = 0.1, inset: float = 0.0) -> List[Part]:
    """
    Description: Four legs at the corners of the frame.
    Parts:
        legs: one leg at each corner.
        Valid options: [4]
    Parameters:
        thickness (float): leg side as a fraction of the frame width, range [0.05, 0.3].
        inset (float): distance of the legs from the frame's sides, as a fraction of its width, range [0, 0.2].
    """
    side = CF.width * thickness
    dx = CF.width / 2 - side / 2 - CF.width * inset
    dz = CF.depth / 2 - side / 2 - CF.width * inset
    return [leg(CoordFrame(side, CF.height, side, CF.x_pos + sx * dx, CF.y_pos, CF.z_pos + sz * dz), 1.0)
            for sx in (-1, 1) for sz in (-1, 1)]
