from typing import List


def _row_bounds(y0: float, y1: float, n: int, g: float) -> List[List[float]]:
    size = (y1 - y0 - g * (n - 1)) / n
    out = []
    cursor = y0
    for i in range(n):
        out.append([cursor, cursor + size])
        cursor = cursor + size + g
    return out


def drawer_stack(CF: CoordFrame, num_drawers: int = 3, num_columns: int = 1, gap: float = 0.02,
                 has_dividers: bool = False) -> List[Part]:
    """
    Description: A bank of drawers filling the frame: num_drawers equal rows of drawers stacked from bottom to top, each row split into num_columns equal drawers, with small gaps between them and optional horizontal divider rails in the gaps between rows.
    Parts:
        drawers: num_columns * num_drawers drawer boxes as deep as the frame; the bottom row is flush with the bottom of the frame and the top row with its top.
        dividers: optional rails across the full width in each of the num_drawers - 1 gaps between rows, as deep as the frame.
        Valid options: [num_columns * num_drawers + (num_drawers - 1 if has_dividers else 0)]
    Parameters:
        num_drawers (int): number of drawer rows, range [2, 6].
        num_columns (int): number of drawers side by side in each row, range [1, 3].
        gap (float): gap between rows as a fraction of the frame height, and between columns as a fraction of the frame width, range [0.01, 0.06].
        has_dividers (bool): fills the gaps between rows with divider rails.
    """
    x0, x1 = CF.x_pos - CF.width / 2, CF.x_pos + CF.width / 2
    y0, y1 = CF.y_pos - CF.height / 2, CF.y_pos + CF.height / 2
    rows = _row_bounds(y0, y1, num_drawers, gap * CF.height)
    cols = _row_bounds(x0, x1, num_columns, gap * CF.width)
    parts = []
    for r, (ya, yb) in enumerate(rows):
        for c, (xa, xb) in enumerate(cols):
            parts.append(make_part(f"drawer_{r}_{c}", xb - xa, yb - ya, CF.depth, (xa + xb) / 2, (ya + yb) / 2, CF.z_pos))
    if has_dividers:
        for r in range(len(rows) - 1):
            ya = rows[r][1]
            yb = rows[r + 1][0]
            parts.append(make_part(f"divider_{r}", CF.width, yb - ya, CF.depth, CF.x_pos, (ya + yb) / 2, CF.z_pos))
    return parts
