from typing import List


def _split_span(lo: float, hi: float, n: int, g: float) -> List[List[float]]:
    each = (hi - lo - (n - 1) * g) / n
    return [[lo + i * (each + g), lo + i * (each + g) + each] for i in range(n)]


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
    x0, x1 = CF.x_pos - CF.width / 2, CF.x_pos + CF.width / 2
    y0, y1 = CF.y_pos - CF.height / 2, CF.y_pos + CF.height / 2
    if split == "vertical":
        cells = [[a, b, y0, y1] for a, b in _split_span(x0, x1, num_doors, gap * CF.width)]
    else:
        cells = [[x0, x1, a, b] for a, b in _split_span(y0, y1, num_doors, gap * CF.height)]
    parts = [make_part(f"door_{i}", c[1] - c[0], c[3] - c[2], CF.depth, (c[0] + c[1]) / 2, (c[2] + c[3]) / 2, CF.z_pos)
             for i, c in enumerate(cells)]
    if has_mullions:
        for i in range(len(cells) - 1):
            a, b = cells[i], cells[i + 1]
            if split == "vertical":
                parts.append(make_part(f"mullion_{i}", b[0] - a[1], CF.height, CF.depth, (a[1] + b[0]) / 2, CF.y_pos, CF.z_pos))
            else:
                parts.append(make_part(f"mullion_{i}", CF.width, b[2] - a[3], CF.depth, CF.x_pos, (a[3] + b[2]) / 2, CF.z_pos))
    return parts
