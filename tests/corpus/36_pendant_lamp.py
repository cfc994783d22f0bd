# corpus: pendant lamp with shade ribs; BUG: raises TypeError (range of a float) when mirror_ribs is True because num_ribs / 2 is a float
# expect: ok
from typing import List

CANOPY_RATIO = 0.3


def pendant_lamp(CF: CoordFrame, cord_length: float = 0.55, rib_width: float = 0.04,
                 num_ribs: int = 6, mirror_ribs: bool = False) -> List[Part]:
    """
    Description: A pendant lamp hanging from the ceiling: a canopy plate at the top of the
        frame, a cord, and a shade at the bottom with vertical decorative ribs along its front
        and back faces.
    Parts:
        canopy: the plate on the ceiling.
        cord: the hanging cord.
        shade: the shade body.
        ribs: num_ribs ribs, half on the front and half on the back.
        Valid options: [num_ribs + 3]
    Parameters:
        cord_length (float): cord length as a fraction of the frame height, range [0.1, 0.8].
        rib_width (float): rib width as a fraction of the shade width, range [0.01, 0.1].
        num_ribs (int): number of ribs, range [2, 12].
        mirror_ribs (bool): places the ribs as mirrored pairs about the centre line.
    """
    top = CF.y_pos + CF.height / 2
    canopy_h = CF.height * 0.03
    cord_h = CF.height * cord_length
    shade_h = CF.height - canopy_h - cord_h
    rib_d = CF.depth * 0.04
    body_d = CF.depth - 2 * rib_d
    sw = CF.width
    parts = [
        make_part("canopy", CF.width * CANOPY_RATIO, canopy_h, body_d * CANOPY_RATIO, CF.x_pos, top - canopy_h / 2, CF.z_pos),
        make_part("cord", 0.01, cord_h, 0.01, CF.x_pos, top - canopy_h - cord_h / 2, CF.z_pos),
        make_part("shade", sw, shade_h, body_d, CF.x_pos, CF.y_pos - CF.height / 2 + shade_h / 2, CF.z_pos),
    ]
    rib_y = parts[-1].y_pos
    rib_w = sw * rib_width
    per_face = (num_ribs + 1) // 2
    xs = []
    if mirror_ribs:
        half = num_ribs / 2
        for i in range(half):
            off = (i + 0.5) * sw / num_ribs
            xs.extend([CF.x_pos - off, CF.x_pos + off])
    else:
        step = (sw - rib_w) / max(per_face - 1, 1)
        xs = [CF.x_pos - sw / 2 + rib_w / 2 + step * k for k in range(per_face)] * 2
    for j, x in enumerate(xs[:num_ribs]):
        face = 1 if j < per_face else -1
        parts.append(make_part(f"rib_{j}", rib_w, shade_h, rib_d, x, rib_y, CF.z_pos + face * (body_d + rib_d) / 2))
    return parts
