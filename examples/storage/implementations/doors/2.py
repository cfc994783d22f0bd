from typing import List


def doors(CF: CoordFrame, num_doors: int = 2, gap: float = 0.01, split: str = "vertical",
          has_mullions: bool = False) -> List[Part]:
    """
    Description: A set of equal cabinet doors covering the front of a cabinet: side by side (a door pair for two) or stacked one above the other, with small gaps between them and optional mullion bars filling the gaps.
    Parts:
        doors: num_doors equal door panels as deep as the frame, together spanning the frame; for "vertical" each is as tall as the frame, for "horizontal" each is as wide as the frame.
        mullions: optional bars in each of the num_doors - 1 gaps between doors, as deep as the frame.
        Valid options: [num_doors + (num_doors - 1 if has_mullions else 0)]
    Parameters:
        num_doors (int): number of doors, range [2, 4].
        gap (float): gap between doors as a fraction of the frame width ("vertical") or height ("horizontal"), range [0.005, 0.05].
        split (str): arrangement of the doors, one of "vertical", "horizontal".
        has_mullions (bool): fills the gaps between the doors with mullion bars.
    """
    # a standard base cabinet front: 60 cm wide, 90 cm tall, 2 cm thick doors
    width = 0.6
    height = 0.9
    thickness = 0.02
    vertical = split == "vertical"
    total = width if vertical else height
    g = gap * total
    each = (total - g * (num_doors - 1)) / num_doors
    parts = []
    for i in range(num_doors):
        c = -total / 2 + each / 2 + i * (each + g)
        if vertical:
            parts.append(make_part(f"door_{i}", each, height, thickness, c, 0.0, 0.0))
        else:
            parts.append(make_part(f"door_{i}", width, each, thickness, 0.0, c, 0.0))
        if has_mullions and i < num_doors - 1:
            m = c + each / 2 + g / 2
            if vertical:
                parts.append(make_part(f"mullion_{i}", g, height, thickness, m, 0.0, 0.0))
            else:
                parts.append(make_part(f"mullion_{i}", width, g, thickness, 0.0, m, 0.0))
    return parts
