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
    rows = num_drawers
    cols = num_columns
    g_y = gap * CF.height
    g_x = gap * CF.width
    h = (CF.height - g_y * (rows - 1)) / rows
    w = (CF.width - g_x * (cols - 1)) / cols
    y_top = CF.y_pos + CF.height / 2
    x_left = CF.x_pos - CF.width / 2
    # rows are listed from the top down, like a real chest of drawers
    drawers = [make_part(f"drawer_r{r}_c{c}", w, h, CF.depth, x_left + c * (w + g_x) + w / 2, y_top - r * (h + g_y) - h / 2, CF.z_pos)
               for r in range(rows) for c in range(cols)]
    dividers = []
    if has_dividers:
        dividers = [make_part(f"rail_{r}", CF.width, g_y, CF.depth, CF.x_pos, y_top - (r + 1) * h - r * g_y - g_y / 2, CF.z_pos)
                    for r in range(rows - 1)]
    return drawers + dividers
