# Valid options that cannot be read (an unclosed bracket): a check error at that line, and the
# function is still probed (the file loads and validates without pruning by part count).
# expect: SD405 11:9
from typing import List


def slab(CF: CoordFrame) -> List[Part]:
    """
    Description: One slab filling the frame.
    Parts:
        Valid options: [1, (2
    """
    return [make_part("slab", CF.width, CF.height, CF.depth, CF.x_pos, CF.y_pos, CF.z_pos)]
