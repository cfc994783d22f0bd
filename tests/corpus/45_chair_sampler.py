# corpus: small chair library with a sample_shape(G_CF) sampler using random.uniform/randint/choice to cut the frame into base, seat and back sub-frames and call the library functions
# expect: ok
from typing import List
import random

SEAT_STYLES = ["flat", "cushioned"]


def chair_legs(CF: CoordFrame, leg_width: float = 0.08, splay: float = 0.0) -> List[Part]:
    """
    Description: Four plain legs at the corners of the frame; splay shifts the legs inwards at
        the back so that the back legs stand closer together than the front legs.
    Parts:
        legs: four legs.
        Valid options: [4]
    Parameters:
        leg_width (float): leg side as a fraction of the frame width, range [0.04, 0.2].
        splay (float): inward shift of the back legs as a fraction of the frame width, range [0.0, 0.1].
    """
    lw = CF.width * leg_width
    ld = min(lw, CF.depth / 3)
    legs = []
    for sz in (-1, 1):
        shift = CF.width * splay if sz < 0 else 0.0
        for sx in (-1, 1):
            legs.append(make_part("leg", lw, CF.height, ld, CF.x_pos + sx * ((CF.width - lw) / 2 - shift),
                                  CF.y_pos, CF.z_pos + sz * (CF.depth - ld) / 2))
    return legs


def chair_seat(CF: CoordFrame, style: str = "flat", cushion_ratio: float = 0.5) -> List[Part]:
    """
    Description: A seat slab filling the frame, or a thinner slab with a cushion on top.
    Parts:
        seat: the seat slab, and the cushion for the cushioned style.
        Valid options: [2]
    Parameters:
        style (str): seat style, one of "flat", "cushioned".
        cushion_ratio (float): cushion height as a fraction of the frame height, range [0.2, 0.8].
    """
    bottom = CF.y_pos - CF.height / 2
    if style == "flat":
        slab_h = CF.height * (1 - cushion_ratio * 0.5)
        lip_h = CF.height - slab_h
        return [make_part("seat", CF.width, slab_h, CF.depth, CF.x_pos, bottom + slab_h / 2, CF.z_pos),
                make_part("seat_lip", CF.width * 0.9, lip_h, CF.depth * 0.9, CF.x_pos, bottom + slab_h + lip_h / 2, CF.z_pos)]
    ch = CF.height * cushion_ratio
    slab_h = CF.height - ch
    return [make_part("seat", CF.width, slab_h, CF.depth, CF.x_pos, bottom + slab_h / 2, CF.z_pos),
            make_part("cushion", CF.width, ch, CF.depth, CF.x_pos, bottom + slab_h + ch / 2, CF.z_pos)]


def slat_back(CF: CoordFrame, num_slats: int = 3, post_width: float = 0.1) -> List[Part]:
    """
    Description: A chair back with two posts, a top rail and vertical slats under the rail.
    Parts:
        posts: two posts.
        top_rail: the top rail.
        slats: vertical slats.
        Valid options: [num_slats + 3]
    Parameters:
        num_slats (int): number of slats, range [1, 7].
        post_width (float): post width as a fraction of the frame width, range [0.05, 0.2].
    """
    pw = CF.width * post_width
    rail_h = CF.height * 0.2
    inner = CF.width - 2 * pw
    top = CF.y_pos + CF.height / 2
    parts = [make_part("post", pw, CF.height, CF.depth, CF.x_pos + s * (CF.width - pw) / 2, CF.y_pos, CF.z_pos)
             for s in (-1, 1)]
    parts.append(make_part("top_rail", inner, rail_h, CF.depth, CF.x_pos, top - rail_h / 2, CF.z_pos))
    slat_h = CF.height - rail_h
    pitch = inner / num_slats
    for i in range(num_slats):
        parts.append(make_part(f"slat_{i}", pitch * 0.5, slat_h, CF.depth * 0.5,
                               CF.x_pos - inner / 2 + pitch * (i + 0.5), CF.y_pos - CF.height / 2 + slat_h / 2, CF.z_pos))
    return parts


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    leg_frac = random.uniform(0.35, 0.5)
    seat_frac = random.uniform(0.06, 0.12)
    back_depth = random.uniform(0.08, 0.15)
    bottom = G_CF.y_pos - G_CF.height / 2
    base_h = G_CF.height * leg_frac
    seat_h = G_CF.height * seat_frac
    back_h = G_CF.height - base_h - seat_h
    base_cf = CoordFrame(G_CF.width, base_h, G_CF.depth, G_CF.x_pos, bottom + base_h / 2, G_CF.z_pos)
    seat_cf = CoordFrame(G_CF.width, seat_h, G_CF.depth, G_CF.x_pos, bottom + base_h + seat_h / 2, G_CF.z_pos)
    bd = G_CF.depth * back_depth
    back_cf = CoordFrame(G_CF.width, back_h, bd, G_CF.x_pos, bottom + base_h + seat_h + back_h / 2,
                         G_CF.z_pos - G_CF.depth / 2 + bd / 2)
    parts = chair_legs(base_cf, leg_width=random.uniform(0.05, 0.12), splay=random.choice([0.0, 0.02, 0.05]))
    parts += chair_seat(seat_cf, style=random.choice(SEAT_STYLES), cushion_ratio=random.uniform(0.3, 0.6))
    parts += slat_back(back_cf, num_slats=random.randint(1, 6), post_width=random.uniform(0.06, 0.15))
    return parts
