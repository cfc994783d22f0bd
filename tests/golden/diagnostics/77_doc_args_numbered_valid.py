# An LLM-style doc-string: "Args:", a numbered list, prose ranges, an enum whose options are
# quoted with either quote and followed by a remark, trailing full stops. No errors.
from typing import List


def split_slab(CF: CoordFrame, share: float = 0.4, style: str = "flat", count: int = 2) -> List[Part]:
    """
    Description: A bottom slab and count - 1 slabs above it, filling the frame.
    Parts:
        slabs: the slabs, bottom first.
        Valid options: [count] (one slab per count).
    Args:
        1. share (float): share of the height taken by the bottom slab, from 0.2 to 0.8.
        2. style (str): 'flat' or "raised" (raised halves the bottom slab).
        3. count (int): number of slabs, between 2 and 4.
    """
    h1 = CF.height * share * (0.5 if style == "raised" else 1.0)
    rest = (CF.height - h1) / (count - 1)
    bottom = CF.y_pos - CF.height / 2
    parts = [make_part("bottom", CF.width, h1, CF.depth, CF.x_pos, bottom + h1 / 2, CF.z_pos)]
    for i in range(count - 1):
        parts.append(make_part(f"slab_{i}", CF.width, rest, CF.depth, CF.x_pos, bottom + h1 + rest * (i + 0.5), CF.z_pos))
    return parts
