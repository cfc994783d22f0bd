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
    row_gap = CF.height * gap
    bottom = CF.y_pos - CF.height / 2
    row_h = (CF.height - row_gap * (num_drawers - 1)) / num_drawers
    # y of each divider rail between two rows
    divider_ys = [bottom + (i + 1) * row_h + i * row_gap + row_gap / 2 for i in range(num_drawers - 1)]
    col_gap = CF.width * gap
    col_w = (CF.width - col_gap * (num_columns - 1)) / num_columns
    parts = []
    for i in range(num_drawers):
        y_top = divider_ys[i] - row_gap / 2
        for j in range(num_columns):
            x = CF.x_pos - CF.width / 2 + j * (col_w + col_gap) + col_w / 2
            parts.append(make_part("drawer_box", col_w, row_h, CF.depth, x, y_top - row_h / 2, CF.z_pos))
    if has_dividers:
        for y in divider_ys:
            parts.append(make_part("frame_bar", CF.width, row_gap, CF.depth, CF.x_pos, y, CF.z_pos))
    return parts
