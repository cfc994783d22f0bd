from typing import List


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
    if split not in ("vertical", "horizontal"):
        raise ValueError(f"split must be vertical or horizontal, got {split}")
    parts = []
    if split == "vertical":
        g = CF.width * gap
        door_w = (CF.width - g * (num_doors - 1)) / num_doors
        x = CF.x_pos - CF.width / 2
        for i in range(num_doors):
            parts.append(make_part("door", door_w, CF.height, CF.depth, x + door_w / 2, CF.y_pos, CF.z_pos))
            x += door_w
            if i < num_doors - 1:
                if has_mullions:
                    parts.append(make_part("frame_bar", g, CF.height, CF.depth, x + g / 2, CF.y_pos, CF.z_pos))
                x += g
    else:
        g = CF.height * gap
        door_h = (CF.height - g * (num_doors - 1)) / num_doors
        y = CF.y_pos - CF.height / 2
        for i in range(num_doors):
            parts.append(make_part("door", CF.width, door_h, CF.depth, CF.x_pos, y + door_h / 2, CF.z_pos))
            y += door_h
            if i < num_doors - 1:
                if has_mullions:
                    parts.append(make_part("frame_bar", CF.width, g, CF.depth, CF.x_pos, y + g / 2, CF.z_pos))
                y += g
    return parts
