# corpus: tolerated habit: an if __name__ == "__main__": demo block at the end (not run); filing cabinet with drawer handles and label holders
# expect: warnings
from typing import List, Optional

HANDLE_PROTRUSION = 0.035


def filing_cabinet(CF: CoordFrame, num_drawers: int = 4, has_labels: bool = True,
                   handle_style: str = "bar", reveal: float = 0.01) -> List[Part]:
    """
    Description: A vertical filing cabinet: a steel case with full-width drawer fronts stacked
        in it, each with a pull handle sticking out at the front and optionally a label holder
        above the handle.
    Parts:
        case: the cabinet body.
        drawer_fronts: one front per drawer.
        handles: one pull per drawer.
        labels: optional label holder per drawer.
        Valid options: [1 + num_drawers * (3 if has_labels else 2)]
    Parameters:
        num_drawers (int): number of drawers, range [2, 6].
        has_labels (bool): adds a label holder on each drawer.
        handle_style (str): pull handle style, one of "bar", "cup", "recessed".
        reveal (float): gap between drawer fronts as a fraction of the frame height, range [0.0, 0.03].
    """
    pull = {"bar": (0.5, 0.04), "cup": (0.25, 0.07), "recessed": (0.6, 0.02)}
    pw_ratio, ph_ratio = pull[handle_style]
    protrude = min(CF.depth * 0.1, HANDLE_PROTRUSION)
    if handle_style == "recessed":
        protrude = protrude / 3
    front_t = CF.depth * 0.03
    case_d = CF.depth - protrude - front_t
    back = CF.z_pos - CF.depth / 2
    floor = CF.y_pos - CF.height / 2
    parts = [make_part("case", CF.width, CF.height, case_d, CF.x_pos, CF.y_pos, back + case_d / 2)]
    gap = CF.height * reveal
    fh = (CF.height - (num_drawers - 1) * gap) / num_drawers
    front_z = back + case_d + front_t / 2
    handle_z = back + case_d + front_t + protrude / 2
    label: Optional[str] = "label" if has_labels else None
    for i in range(num_drawers):
        y = floor + fh / 2 + i * (fh + gap)
        parts.append(make_part(f"drawer_{i}", CF.width, fh, front_t, CF.x_pos, y, front_z))
        parts.append(make_part(f"pull_{i}", CF.width * pw_ratio, fh * ph_ratio * 2, protrude, CF.x_pos, y, handle_z))
        if label is not None:
            parts.append(make_part(f"{label}_{i}", CF.width * 0.2, fh * 0.1, protrude * 0.3,
                                   CF.x_pos, y + fh * 0.25, back + case_d + front_t + protrude * 0.15))
    return parts


if __name__ == "__main__":
    demo = CoordFrame(0.46, 1.32, 0.62, 0.0, 0.66, 0.0)
    parts = filing_cabinet(demo, num_drawers=4)
    assert len(parts) == 13
    for p in parts:
        assert p.width > 0 and p.height > 0 and p.depth > 0
