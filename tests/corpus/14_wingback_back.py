# corpus: wingback chair back with tufting buttons: math.hypot, math.floor, nested comprehension over rows and columns, bool flag changing count, multiple Valid options expressions
# expect: ok
from typing import List
import math


def wingback_back(CF: CoordFrame, panel_thickness: float = 0.3, wing_height: float = 0.55,
                  wing_thickness: float = 0.12, tufted: bool = True, tuft_rows: int = 3,
                  tuft_cols: int = 4) -> List[Part]:
    """
    Description: An upholstered wingback: a thick back panel along the back of the frame with a
        wing on each side of its upper part reaching to the front of the frame, optionally
        tufted with a grid of buttons on the front face of the panel.
    Parts:
        back_panel: the upholstered back.
        wings: left and right wings.
        buttons: tufting buttons in a grid, when tufted.
        Valid options: [3, 3 + tuft_rows * tuft_cols]
    Parameters:
        panel_thickness (float): back panel thickness as a fraction of the frame depth, range [0.1, 0.6].
        wing_height (float): wing height as a fraction of the frame height, range [0.2, 0.9].
        wing_thickness (float): wing thickness as a fraction of the frame width, range [0.05, 0.25].
        tufted (bool): adds tufting buttons on the panel.
        tuft_rows (int): rows of buttons, range [1, 5].
        tuft_cols (int): columns of buttons, range [1, 6].
    """
    pd = CF.depth * panel_thickness
    back = CF.z_pos - CF.depth / 2
    top = CF.y_pos + CF.height / 2
    wt = CF.width * wing_thickness
    wh = CF.height * wing_height
    wing_d = CF.depth - pd
    parts = [make_part("back_panel", CF.width, CF.height, pd, CF.x_pos, CF.y_pos, back + pd / 2)]
    for sign in (-1, 1):
        parts.append(make_part("wing", wt, wh, wing_d, CF.x_pos + sign * (CF.width - wt) / 2,
                               top - wh / 2, back + pd + wing_d / 2))
    if not tufted:
        return parts
    face_w = CF.width - 2 * wt
    # button size from the diagonal of one tuft cell, but never more than a fifth of the cell
    cell_w = face_w / tuft_cols
    cell_h = CF.height / tuft_rows
    diag = math.hypot(cell_w, cell_h)
    button = min(diag * 0.08, cell_w / 5, cell_h / 5)
    button_d = min(button, wing_d / 2)
    grid = [(r, c) for r in range(tuft_rows) for c in range(tuft_cols)]
    z = back + pd + button_d / 2
    for r, c in grid:
        x = CF.x_pos - face_w / 2 + cell_w * (c + 0.5)
        y = CF.y_pos - CF.height / 2 + cell_h * (r + 0.5)
        level = math.floor(r * 10 / tuft_rows)
        parts.append(make_part(f"button_r{r}c{c}_{level}", button, button, button_d, x, y, z))
    return parts
