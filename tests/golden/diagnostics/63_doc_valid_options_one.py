# Valid options must be integers > 1.
# expect: SD405 6:5
from typing import List


def slab(CF: CoordFrame, t: float = 0.5, style: str = "flat") -> List[Part]:
    """
    Description: Two slabs stacked to fill the frame.
    Parts:
        slabs: a bottom slab and a top slab.
        Valid options: [1]
    Parameters:
        t (float): share of the height taken by the bottom slab, range [0.1, 0.9].
        style (str): how the slabs are split, one of "flat", "raised".
    """
    h1 = CF.height * t
    if style == "raised":
        h1 = h1 * 0.5
    h2 = CF.height - h1
    bottom = CF.y_pos - CF.height / 2
    return [make_part(style, CF.width, CF.height, CF.depth, CF.x_pos, CF.y_pos, CF.z_pos + 0 * h2 * bottom)]
