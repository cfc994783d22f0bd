# corpus: garden fence run with an optional centre gate; BUG: raises ZeroDivisionError when has_gate is True with the default num_panels = 2 ((n - 1) // 2 == 0 panels left of the gate)
# expect: ok
from typing import List


def garden_fence(CF: CoordFrame, num_panels: int = 2, post_width: float = 0.05,
                 panel_height: float = 0.85, has_gate: bool = False, panel_inset: float = 0.3) -> List[Part]:
    """
    Description: A run of garden fence: posts at both ends and between panels, solid board
        panels between the posts, and optionally a gate with a latch in place of the middle
        panel, with the fixed panels shared out on both sides of it.
    Parts:
        posts: num_panels + 1 posts.
        panels: the infill panels.
        gate: optional gate leaf and latch.
        Valid options: [2 * num_panels + 1, 2 * num_panels + 2]
    Parameters:
        num_panels (int): number of panel bays, range [2, 8].
        post_width (float): post width as a fraction of the run width, range [0.02, 0.1].
        panel_height (float): panel height as a fraction of the post height, range [0.5, 0.95].
        has_gate (bool): replaces the middle bay with a gate.
        panel_inset (float): how far the panels sit behind the post fronts, as a fraction of the depth, range [0.0, 0.5].
    """
    post = CF.width * post_width
    x0 = CF.x_pos - CF.width / 2
    floor = CF.y_pos - CF.height / 2
    slot = (CF.width - post) / num_panels
    parts = [make_part(f"post_{i}", post, CF.height, CF.depth, x0 + post / 2 + i * slot, CF.y_pos, CF.z_pos)
             for i in range(num_panels + 1)]
    ph = CF.height * panel_height
    pd = CF.depth * (1 - panel_inset) * 0.5
    pz = CF.z_pos + CF.depth / 2 - CF.depth * panel_inset * 0.5 - pd / 2
    bay_w = slot - post

    def panel(name: str, cx: float) -> Part:
        return make_part(name, bay_w, ph, pd, cx, floor + ph / 2, pz)

    if not has_gate:
        parts += [panel(f"panel_{i}", x0 + post / 2 + (i + 0.5) * slot) for i in range(num_panels)]
        return parts
    left = (num_panels - 1) // 2
    right = num_panels - 1 - left
    left_pitch = left * slot / left
    right_pitch = right * slot / right
    for i in range(left):
        parts.append(panel(f"panel_L{i}", x0 + post / 2 + (i + 0.5) * left_pitch))
    gx = x0 + post / 2 + (left + 0.5) * slot
    parts.append(make_part("gate_leaf", bay_w * 0.96, ph * 0.9, pd, gx, floor + ph * 0.05 + ph * 0.45, pz))
    parts.append(make_part("latch", bay_w * 0.1, ph * 0.05, pd * 0.5, gx + bay_w * 0.45, floor + ph * 0.6, pz))
    for j in range(right):
        parts.append(panel(f"panel_R{j}", x0 + post / 2 + (left + 1 + j + 0.5) * right_pitch))
    return parts
