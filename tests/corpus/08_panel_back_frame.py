# corpus: framed panel chair back: frame built as a list then extended, early return for the flat style, multiple returns, list slicing of panel rows, .dimensions/.position tuple unpacking
# expect: ok
from typing import List


def panel_back(CF: CoordFrame, frame_width: float = 0.12, panel_style: str = "flat",
               split_panel: bool = False, panel_inset: float = 0.4) -> List[Part]:
    """
    Description: A chair back made of a rectangular frame (two stiles, a top and a bottom rail)
        holding a thinner panel; the panel can be split in two by a middle rail and can have a
        raised field on its front face.
    Parts:
        frame: left and right stiles, top and bottom rails.
        middle_rail: optional rail splitting the panel.
        panels: one or two panels inside the frame.
        fields: a raised field on each panel, for the raised style.
        Valid options: [5, 6, 7, 9]
    Parameters:
        frame_width (float): width of the frame members as a fraction of the frame width, range [0.05, 0.25].
        panel_style (str): look of the panel, one of "flat", "raised".
        split_panel (bool): splits the panel with a middle rail.
        panel_inset (float): panel thickness as a fraction of the frame depth, range [0.2, 0.8].
    """
    fw = CF.width * frame_width
    rail_h = min(fw, CF.height / 4)
    left = CF.x_pos - CF.width / 2
    right = CF.x_pos + CF.width / 2
    top = CF.y_pos + CF.height / 2
    bottom = CF.y_pos - CF.height / 2
    inner_w = CF.width - 2 * fw
    frame = [
        make_part("left_stile", fw, CF.height, CF.depth, left + fw / 2, CF.y_pos, CF.z_pos),
        make_part("right_stile", fw, CF.height, CF.depth, right - fw / 2, CF.y_pos, CF.z_pos),
        make_part("top_rail", inner_w, rail_h, CF.depth, CF.x_pos, top - rail_h / 2, CF.z_pos),
        make_part("bottom_rail", inner_w, rail_h, CF.depth, CF.x_pos, bottom + rail_h / 2, CF.z_pos),
    ]
    pd = CF.depth * panel_inset
    panel_z = CF.z_pos - CF.depth / 2 + pd / 2
    open_lo, open_hi = bottom + rail_h, top - rail_h
    if split_panel:
        mid_h = rail_h * 0.75
        mid_y = (open_lo + open_hi) / 2
        frame.append(make_part("middle_rail", inner_w, mid_h, CF.depth, CF.x_pos, mid_y, CF.z_pos))
        rows = [(open_lo, mid_y - mid_h / 2), (mid_y + mid_h / 2, open_hi)]
    else:
        rows = [(open_lo, open_hi)]
    panels = [make_part(f"panel_{i}", inner_w, hi - lo, pd, CF.x_pos, (lo + hi) / 2, panel_z)
              for i, (lo, hi) in enumerate(rows)]
    if panel_style == "flat":
        return frame + panels
    fields = []
    field_d = (CF.depth - pd) / 2
    for p in panels[:]:
        w, h, _ = p.dimensions
        x, y, _ = p.position
        fields.append(make_part(p.name + "_field", w * 0.7, h * 0.7, field_d,
                                x, y, panel_z + pd / 2 + field_d / 2))
    return frame + panels + fields
