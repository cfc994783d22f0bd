# expect: SD506 32:12
# expect: SD302 32:12
from typing import List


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


def two_slabs(CF: CoordFrame) -> List[Part]:
    """
    Description: The slab twice.
    Parts:
        slabs: four slabs.
        Valid options: [4]
    """
    return slab(CF, 0.5, "flat", 3) + slab(CF)
# A library function called with too many positional arguments. SD3xx is the check error; the TypeError is raised when
# the call runs, as in CPython (SD506 from the probe, at the call).
