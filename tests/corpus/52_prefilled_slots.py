# corpus: a list pre-filled with None and filled in by index, and a result variable that is None until a branch sets it: the interface contract leaves both to the run (not rejected), and the results equal CPython's
# expect: ok
from typing import List


def drawer_column(CF: CoordFrame, num_drawers: int = 3, reverse: bool = False) -> List[Part]:
    """
    Description: Drawers stacked to fill the frame, optionally numbered from the top.
    Parts:
        drawers: one drawer front per row.
        Valid options: [num_drawers]
    Parameters:
        num_drawers (int): number of drawers, range [2, 5].
        reverse (bool): number the drawers from the top.
    """
    fronts = [None] * num_drawers
    pitch = CF.height / num_drawers
    for i in range(num_drawers):
        y = CF.y_pos - CF.height / 2 + pitch * (i + 0.5)
        fronts[i] = make_part(f"drawer_{i}", CF.width, pitch, CF.depth, CF.x_pos, y, CF.z_pos)
    result = None
    if reverse:
        result = fronts[::-1]
    else:
        result = fronts
    return result
