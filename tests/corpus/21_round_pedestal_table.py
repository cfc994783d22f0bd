# corpus: round pedestal table approximated by bands (math.sqrt of the circle equation, slices zs[1:-1]); BUG: raises ValueError (math domain error) when foot_ratio is scaled down (x0.7) or num_bands grows
# expect: ok
from typing import List
import math


def round_pedestal_table(CF: CoordFrame, num_bands: int = 5, top_thickness: float = 0.05,
                         column_width: float = 0.12, foot_ratio: float = 0.45,
                         foot_height: float = 0.05) -> List[Part]:
    """
    Description: A round (or oval) pedestal table. The top is approximated by parallel bands
        running left to right whose widths follow the ellipse inscribed in the frame; a column
        stands on a round foot plate built from the middle bands.
    Parts:
        top_bands: num_bands bands making up the round top.
        column: the central column.
        foot_bands: the bands of the foot plate, one fewer than the top on each side.
        Valid options: [2 * num_bands - 1]
    Parameters:
        num_bands (int): number of bands the top is cut into, range [3, 9].
        top_thickness (float): top thickness as a fraction of the frame height, range [0.02, 0.1].
        column_width (float): column side as a fraction of the frame width, range [0.05, 0.3].
        foot_ratio (float): foot plate radius as a fraction of the top radius, range [0.3, 0.8].
        foot_height (float): foot plate height as a fraction of the frame height, range [0.02, 0.1].
    """
    band_d = CF.depth / num_bands
    # band centres in unit-circle coordinates, -1 (back) .. 1 (front)
    us = [-1 + (k + 0.5) * 2 / num_bands for k in range(num_bands)]
    raw = [math.sqrt(1 - u * u) for u in us]
    widest = max(raw)
    th = CF.height * top_thickness
    fh = CF.height * foot_height
    top_y = CF.y_pos + CF.height / 2 - th / 2
    floor = CF.y_pos - CF.height / 2
    parts = []
    for k, u in enumerate(us):
        w = raw[k] / widest * CF.width
        parts.append(make_part(f"top_band_{k}", w, th, band_d, CF.x_pos, top_y, CF.z_pos + u * CF.depth / 2))
    col_w = CF.width * column_width
    col_h = CF.height - th - fh
    parts.append(make_part("column", col_w, col_h, min(col_w, band_d), CF.x_pos, floor + fh + col_h / 2, CF.z_pos))
    # the foot reuses the inner top bands; each band's half width from x^2 + u^2 = r^2
    for k, u in enumerate(us[1:-1], start=1):
        half = math.sqrt(foot_ratio ** 2 - u ** 2)
        parts.append(make_part(f"foot_band_{k}", 2 * half / widest * CF.width / 2, fh, band_d,
                               CF.x_pos, floor + fh / 2, CF.z_pos + u * CF.depth / 2))
    return parts
