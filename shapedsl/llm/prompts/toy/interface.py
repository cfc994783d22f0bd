from typing import List


def bed_base(CF: CoordFrame, num_legs: int = 4, frame_height: float = 0.4,
             leg_width: float = 0.1) -> List[Part]:
    """
    Description: A bed base: a mattress frame slab on top, carried by legs along the left and right sides.
    Parts:
        frame: one slab as wide and deep as the frame, at the top.
        legs: num_legs legs under the slab, half on each side, evenly spaced along z.
        Valid options: [1 + num_legs]
    Parameters:
        num_legs (int): number of legs, an even number, range [4, 8].
        frame_height (float): height of the slab as a fraction of the frame height, range [0.1, 0.8].
        leg_width (float): side of each leg as a fraction of the frame width, range [0.03, 0.2].
    """
    ...


def headboard(CF: CoordFrame, style: str = "slats", num_slats: int = 4) -> List[Part]:
    """
    Description: A headboard filling the frame: a solid panel, or two posts with vertical slats between them.
    Parts:
        panel: a solid panel under a cap rail, filling the frame ("panel"), or two full-height posts at the sides joined by a top rail ("slats").
        slats: num_slats vertical slats evenly spaced between the posts, hanging from the top rail to the bottom of the frame ("slats" only).
        Valid options: [2 if style == "panel" else 3 + num_slats]
    Parameters:
        style (str): construction, one of "panel", "slats".
        num_slats (int): number of slats between the posts, range [2, 8].
    """
    ...
