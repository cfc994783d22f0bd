# An exact copy of the documented preamble (up to whitespace, comments, doc-strings, annotations) is skipped with warnings
# expect-warning: SD207 8:7
# expect-warning: SD207 20:7
# expect-warning: SD207 31:5
from typing import List


class Part:
    """A cuboid."""
    def __init__(self, width: float, height: float, depth: float, x_pos: float, y_pos: float, z_pos: float, name=None):
        self.width  = width   # size along x
        self.height = height
        self.depth  = depth
        self.x_pos  = x_pos
        self.y_pos  = y_pos
        self.z_pos  = z_pos
        self.name   = name


class CoordFrame:
    def __init__(self, width, height, depth,
                 x_pos, y_pos, z_pos):
        self.width = width
        self.height = height
        self.depth = depth
        self.x_pos = x_pos
        self.y_pos = y_pos
        self.z_pos = z_pos


def make_part(part_name: str, width: float, height: float, depth: float,
              x_pos: float, y_pos: float, z_pos: float) -> Part:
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
