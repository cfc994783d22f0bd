# A copied make_part that scales the width is not the documented one: CPython would run it, so it is an error (SD212)
# expect: SD212 6:5
from typing import List


def make_part(part_name, width, height, depth, x_pos, y_pos, z_pos):
    return Part(width * 2, height, depth, x_pos, y_pos, z_pos, name=part_name)


def slab(CF: CoordFrame, t: float = 0.5, style: str = "flat") -> List[Part]:
    """
    Description: Two slabs stacked to fill the frame.
    Parts:
        slabs: a bottom slab and a top slab.
        Valid options: [2]
    Parameters:
        t (float): share of the height taken by the bottom slab, range [0.1, 0.9].
        style (str): how the slabs are split, one of "flat", "raised".
    """
    h1 = CF.height * t
    if style == "raised":
        h1 = h1 * 0.5
    h2 = CF.height - h1
    bottom = CF.y_pos - CF.height / 2
    return [make_part("bottom", CF.width, h1, CF.depth, CF.x_pos, bottom + h1 / 2, CF.z_pos),
            make_part("top", CF.width, h2, CF.depth, CF.x_pos, bottom + h1 + h2 / 2, CF.z_pos)]
