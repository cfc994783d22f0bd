# One branch falls off the end of the function and returns None (SD703).
# expect: SD703 20:5
from typing import List


def slabs(CF: CoordFrame, t: float = 0.5) -> List[Part]:
    """
    Description: Slabs that fill the frame.
    Parts:
        slabs: the slabs.
        Valid options: [2]
    Parameters:
        t (float): share of the height of the bottom slab, range [0.1, 0.9].
    """
    h1 = CF.height * t
    h2 = CF.height - h1
    bottom = CF.y_pos - CF.height / 2
    low = make_part("bottom", CF.width, h1, CF.depth, CF.x_pos, bottom + h1 / 2, CF.z_pos)
    high = make_part("top", CF.width, h2, CF.depth, CF.x_pos, bottom + h1 + h2 / 2, CF.z_pos)
    if t < 0.9:
        return [low, high]
