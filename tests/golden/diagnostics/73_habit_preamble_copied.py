# A copied preamble that is not the documented one (a __repr__ added, CoordFrame cut short) is an error: CPython would run the copy
# expect: SD212 8:7
# expect: SD212 22:7
# expect-warning: SD207 27:5
from typing import List


class Part:
    def __init__(self, width, height, depth, x_pos, y_pos, z_pos, name=None):
        self.width = width
        self.height = height
        self.depth = depth
        self.x_pos = x_pos
        self.y_pos = y_pos
        self.z_pos = z_pos
        self.name = name

    def __repr__(self):
        return f"Part({self.width}, {self.height})"


class CoordFrame:
    def __init__(self, width, height, depth, x_pos, y_pos, z_pos):
        self.width = width


def make_part(part_name, width, height, depth, x_pos, y_pos, z_pos):
    return Part(width, height, depth, x_pos, y_pos, z_pos, name=part_name)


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
