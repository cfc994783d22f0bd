from typing import List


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
    gy = gap * CF.height
    gx = gap * CF.width
    drawer_h = (CF.height - (num_drawers - 1) * gy) / num_drawers
    drawer_w = (CF.width - (num_columns - 1) * gx) / num_columns
    bottom = CF.y_pos - CF.height / 2
    left = CF.x_pos - CF.width / 2

    parts = []
    for row in range(num_drawers):
        y = bottom + drawer_h / 2 + row * (drawer_h + gy)
        for col in range(num_columns):
            x = left + drawer_w / 2 + col * (drawer_w + gx)
            parts.append(make_part(f"drawer_{row}_{col}", drawer_w, drawer_h, CF.depth, x, y, CF.z_pos))
    if has_dividers:
        for row in range(num_drawers - 1):
            y = bottom + (row + 1) * drawer_h + row * gy + gy / 2
            parts.append(make_part(f"divider_{row}", CF.width, gy, CF.depth, CF.x_pos, y, CF.z_pos))
    return parts
