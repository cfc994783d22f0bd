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
    horizontal = split == "horizontal"
    span = CF.height if horizontal else CF.width
    g = gap * span
    size = (span - (num_doors - 1) * g) / num_doors
    start = (CF.y_pos - CF.height / 2) if horizontal else (CF.x_pos - CF.width / 2)

    parts = []
    for i in range(num_doors):
        c = start + size / 2 + i * (size + g)
        if horizontal:
            parts.append(make_part(f"door_{i}", CF.width, size, CF.depth, CF.x_pos, c, CF.z_pos))
        else:
            parts.append(make_part(f"door_{i}", size, CF.height, CF.depth, c, CF.y_pos, CF.z_pos))
    if has_mullions:
        for i in range(num_doors - 1):
            c = start + (i + 1) * size + i * g + g / 2
            if horizontal:
                parts.append(make_part(f"mullion_{i}", CF.width, g, CF.depth, CF.x_pos, c, CF.z_pos))
            else:
                parts.append(make_part(f"mullion_{i}", g, CF.height, CF.depth, c, CF.y_pos, CF.z_pos))
    return parts
