# corpus: a rarely taken branch with a typo (an undefined name): the file loads, the branch raises NameError exactly where CPython does, every other call returns CPython's result
# expect: ok
from typing import List


def plank_shelf(CF: CoordFrame, num_planks: int = 3, beveled: bool = False, gap: float = 0.1) -> List[Part]:
    """
    Description: Horizontal planks stacked in the frame with equal gaps between them.
    Parts:
        planks: the planks, bottom to top.
        Valid options: [num_planks]
    Parameters:
        num_planks (int): number of planks, range [2, 6].
        beveled (bool): thinner planks (the branch with the typo).
        gap (float): gap between planks as a fraction of the pitch, range [0.05, 0.5].
    """
    pitch = CF.height / num_planks
    thick = pitch * (1 - gap)
    if beveled:
        thick = thick * bevel_ratio
    parts = []
    for i in range(num_planks):
        y = CF.y_pos - CF.height / 2 + pitch * (i + 0.5)
        parts.append(make_part(f"plank_{i}", CF.width, thick, CF.depth, CF.x_pos, y, CF.z_pos))
    return parts
