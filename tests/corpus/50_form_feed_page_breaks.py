# corpus: form feeds (page breaks) in leading whitespace, as some editors and LLM transcripts leave them: CPython resets the column at a form feed, so does shapedsl
# expect: ok
from typing import List


def two_slabs(CF: CoordFrame, split: float = 0.4, flip: bool = False) -> List[Part]:
    """
    Description: Two slabs stacked to fill the frame.
    Parts:
        slabs: a bottom and a top slab.
        Valid options: [2]
    Parameters:
        split (float): share of the height taken by the bottom slab, range [0.1, 0.9].
        flip (bool): swap the two slabs.
    """
    h1 = CF.height * split
    if flip:
        h1 = CF.height - h1
      h2 = CF.height - h1
    bottom = CF.y_pos - CF.height / 2
    return [make_part("bottom", CF.width, h1, CF.depth, CF.x_pos, bottom + h1 / 2, CF.z_pos),
            make_part("top", CF.width, h2, CF.depth, CF.x_pos, bottom + h1 + h2 / 2, CF.z_pos)]
