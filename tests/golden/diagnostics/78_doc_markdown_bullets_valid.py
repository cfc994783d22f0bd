# Markdown fields, bullets, backticked names, Valid options of an enum under its parameter,
# a range written "min ..., max ...". No errors.
from typing import List


def panel_pair(CF: CoordFrame, gap_share: float = 0.5, orientation: str = "vertical") -> List[Part]:
    """
    **Description:** Two panels side by side (or one above the other) filling the frame.
    **Parts:**
    - panels: the two panels.
    - Valid options: [2].
    **Parameters:**
    - `gap_share` (float): where the split lies, min 0.3, max 0.7.
    - `orientation` (str): how the frame is split.
        Valid options: "vertical", 'horizontal' (vertical is the usual one).
    """
    lo = (CF.x_pos - CF.width / 2, CF.y_pos - CF.height / 2)
    if orientation == "vertical":
        w1 = CF.width * gap_share
        w2 = CF.width - w1
        return [make_part("left", w1, CF.height, CF.depth, lo[0] + w1 / 2, CF.y_pos, CF.z_pos),
                make_part("right", w2, CF.height, CF.depth, lo[0] + w1 + w2 / 2, CF.y_pos, CF.z_pos)]
    h1 = CF.height * gap_share
    h2 = CF.height - h1
    return [make_part("low", CF.width, h1, CF.depth, CF.x_pos, lo[1] + h1 / 2, CF.z_pos),
            make_part("high", CF.width, h2, CF.depth, CF.x_pos, lo[1] + h1 + h2 / 2, CF.z_pos)]
