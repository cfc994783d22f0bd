from typing import List


def handle_pair(CF: CoordFrame, handle_width: float = 0.25, handle_style: str = "cross",
                stem_height: float = 0.6) -> List[Part]:
    """
    Description: The two handles of a two-handle faucet (hot and cold), one at the left end and
        one at the right end of the frame, mirror images of each other, each handle_width of the
        frame wide. A "knob" handle is one block as tall and deep as the frame. A "cross" handle
        is a narrow stem (half the handle's width and depth) standing on the bottom of the frame
        under a cap that is as wide as the handle, as deep as the frame and reaches its top.
    Parts:
        handles: two switch boxes ("knob") or a stem and a cap per side ("cross").
        Valid options: [2 if handle_style == "knob" else 4]
    Parameters:
        handle_width (float): width of one handle as a fraction of the frame width, range [0.05, 0.45].
        handle_style (str): shape of the handles, one of "cross", "knob".
        stem_height (float): height of a cross handle's stem as a fraction of the frame height, range [0.1, 0.9].
    """
    parts = []
    hw = handle_width * CF.width
    for side in [-1, 1]:
        x = side * 0.3
        if handle_style == "knob":
            parts.append(make_part("switch", hw, CF.height, CF.depth, x, CF.height / 2, 0.0))
        else:
            stem_h = stem_height * CF.height
            parts.append(make_part("switch", hw / 2, stem_h, CF.depth / 2, x, stem_h / 2, 0.0))
            parts.append(make_part("switch", hw, CF.height - stem_h, CF.depth, x, stem_h + (CF.height - stem_h) / 2, 0.0))
    return parts
