"""Reference table library (shapedsl example): one correct implementation of every interface function."""
from typing import List
import random


def four_leg_base_with_aprons(CF: CoordFrame, leg_width: float = 0.06, leg_depth: float = 0.06,
                              apron_height: float = 0.12, stretcher_style: str = "h",
                              stretcher_height: float = 0.2) -> List[Part]:
    """
    Description: A classic table base: four full-height legs in the corners of the frame, joined under the top by four aprons that run between the legs, optionally braced lower down by stretchers.
    Parts:
        legs: four vertical legs, one in each corner of the frame, flush with its sides.
        aprons: four boards at the top of the frame between neighbouring legs (front and back along x, left and right along z), on the leg centre lines, half as thick as the legs.
        stretchers: none; the same four bars at stretcher height ("box"); or a bar along z on each side plus a cross bar along x between them ("h").
        Valid options: [8, 11, 12]
    Parameters:
        leg_width (float): leg size along x as a fraction of the frame width, range [0.02, 0.2].
        leg_depth (float): leg size along z as a fraction of the frame depth, range [0.02, 0.3].
        apron_height (float): height of the aprons as a fraction of the frame height, range [0.03, 0.3].
        stretcher_style (str): lower bracing, one of "none", "box", "h".
        stretcher_height (float): height of the stretcher centres above the bottom of the frame as a fraction of the frame height (stretchers are 4% of the frame height thick), range [0.05, 0.6].
    """
    lw = leg_width * CF.width
    ld = leg_depth * CF.depth
    ah = apron_height * CF.height
    x_l = CF.x_pos - CF.width / 2 + lw / 2
    x_r = CF.x_pos + CF.width / 2 - lw / 2
    z_b = CF.z_pos - CF.depth / 2 + ld / 2
    z_f = CF.z_pos + CF.depth / 2 - ld / 2
    top = CF.y_pos + CF.height / 2
    inner_w = CF.width - 2 * lw
    inner_d = CF.depth - 2 * ld

    parts = []
    for zname, z in [("back", z_b), ("front", z_f)]:
        for xname, x in [("left", x_l), ("right", x_r)]:
            parts.append(make_part(f"leg_{zname}_{xname}", lw, CF.height, ld, x, CF.y_pos, z))

    def ring(prefix: str, y: float, h: float) -> List[Part]:
        return [
            make_part(f"{prefix}_back", inner_w, h, 0.5 * ld, CF.x_pos, y, z_b),
            make_part(f"{prefix}_front", inner_w, h, 0.5 * ld, CF.x_pos, y, z_f),
            make_part(f"{prefix}_left", 0.5 * lw, h, inner_d, x_l, y, CF.z_pos),
            make_part(f"{prefix}_right", 0.5 * lw, h, inner_d, x_r, y, CF.z_pos),
        ]

    parts += ring("apron", top - ah / 2, ah)
    st = 0.04 * CF.height
    sy = CF.y_pos - CF.height / 2 + stretcher_height * CF.height
    if stretcher_style == "box":
        parts += ring("stretcher", sy, st)
    elif stretcher_style == "h":
        parts.append(make_part("stretcher_left", 0.5 * lw, st, inner_d, x_l, sy, CF.z_pos))
        parts.append(make_part("stretcher_right", 0.5 * lw, st, inner_d, x_r, sy, CF.z_pos))
        parts.append(make_part("stretcher_middle", inner_w + 0.5 * lw, st, 0.5 * ld, CF.x_pos, sy, CF.z_pos))
    return parts


def trestle_base(CF: CoordFrame, foot_height: float = 0.08, upright_width: float = 0.08,
                 upright_depth: float = 0.3, upright_style: str = "single",
                 has_top_bearers: bool = True, has_stretcher: bool = True) -> List[Part]:
    """
    Description: A trestle base: at the left and right ends of the frame a foot runner along z on the floor carries one wide upright or a pair of legs, optionally capped by a top bearer along z; an optional stretcher along x joins the two trestles under the top.
    Parts:
        feet: two runners along z on the bottom of the frame, flush with its left and right sides, as deep as the frame.
        uprights: on each foot either one upright centred in depth ("single") or two legs at its front and back ends ("double").
        top_bearers: optional bars along z at the top of the frame above each foot, as deep as the frame.
        stretcher: an optional bar along x at the top of the frame between the inner faces of the uprights, centred in depth.
        Valid options: [2 * (1 + (1 if upright_style == "single" else 2) + (1 if has_top_bearers else 0)) + (1 if has_stretcher else 0)]
    Parameters:
        foot_height (float): height of the feet, top bearers and stretcher as a fraction of the frame height, range [0.03, 0.2].
        upright_width (float): width along x of feet, uprights and bearers as a fraction of the frame width, range [0.02, 0.2].
        upright_depth (float): depth along z of each upright as a fraction of the frame depth, range [0.05, 0.45].
        upright_style (str): uprights per trestle, one of "single", "double".
        has_top_bearers (bool): adds a bearer along z on top of each trestle.
        has_stretcher (bool): adds the stretcher between the trestles.
    """
    uw = upright_width * CF.width
    ud = upright_depth * CF.depth
    fh = foot_height * CF.height
    bottom = CF.y_pos - CF.height / 2
    top = CF.y_pos + CF.height / 2
    up_bottom = bottom + fh
    up_top = top - fh if has_top_bearers else top

    if upright_style == "single":
        up_zs = [CF.z_pos]
    else:
        up_zs = [CF.z_pos - CF.depth / 2 + ud / 2, CF.z_pos + CF.depth / 2 - ud / 2]

    parts = []
    for side, x in [("left", CF.x_pos - CF.width / 2 + uw / 2), ("right", CF.x_pos + CF.width / 2 - uw / 2)]:
        parts.append(make_part(f"foot_{side}", uw, fh, CF.depth, x, bottom + fh / 2, CF.z_pos))
        for j, z in enumerate(up_zs):
            parts.append(make_part(f"upright_{side}_{j}", uw, up_top - up_bottom, ud, x, (up_top + up_bottom) / 2, z))
        if has_top_bearers:
            parts.append(make_part(f"top_bearer_{side}", uw, fh, CF.depth, x, top - fh / 2, CF.z_pos))
    if has_stretcher:
        parts.append(make_part("stretcher", CF.width - 2 * uw, fh, 0.5 * ud, CF.x_pos, top - fh / 2, CF.z_pos))
    return parts


def pedestal_base(CF: CoordFrame, foot_style: str = "slab", foot_height: float = 0.08,
                  column_width: float = 0.25, has_top_plate: bool = True,
                  plate_width: float = 0.6) -> List[Part]:
    """
    Description: A pedestal base: one central column standing on a floor foot that spans the whole frame, with an optional flat plate on top of the column that carries the table top.
    Parts:
        foot: on the bottom of the frame, either one slab as wide and deep as the frame ("slab") or two crossing bars, one along x and one along z, each spanning the frame ("cross").
        column: one vertical column centred in the frame, from the top of the foot up to the plate (or the top of the frame).
        plate: an optional flat plate centred on the column, flush with the top of the frame, as thick as the foot.
        Valid options: [(1 if foot_style == "slab" else 2) + 1 + (1 if has_top_plate else 0)]
    Parameters:
        foot_style (str): shape of the foot, one of "slab", "cross".
        foot_height (float): thickness of the foot and of the plate as a fraction of the frame height, range [0.02, 0.2].
        column_width (float): column width and depth as fractions of the frame width and depth (also the width of the cross bars), range [0.05, 0.5].
        has_top_plate (bool): adds the plate on top of the column.
        plate_width (float): plate width and depth as fractions of the frame width and depth, range [0.1, 1.0].
    """
    fh = foot_height * CF.height
    bottom = CF.y_pos - CF.height / 2
    top = CF.y_pos + CF.height / 2
    cw = column_width * CF.width
    cd = column_width * CF.depth

    parts = []
    if foot_style == "slab":
        parts.append(make_part("foot", CF.width, fh, CF.depth, CF.x_pos, bottom + fh / 2, CF.z_pos))
    else:
        parts.append(make_part("foot_x", CF.width, fh, cd, CF.x_pos, bottom + fh / 2, CF.z_pos))
        parts.append(make_part("foot_z", cw, fh, CF.depth, CF.x_pos, bottom + fh / 2, CF.z_pos))

    column_top = top - fh if has_top_plate else top
    column_h = column_top - (bottom + fh)
    parts.append(make_part("column", cw, column_h, cd, CF.x_pos, bottom + fh + column_h / 2, CF.z_pos))
    if has_top_plate:
        parts.append(make_part("top_plate", plate_width * CF.width, fh, plate_width * CF.depth, CF.x_pos, top - fh / 2, CF.z_pos))
    return parts


def shelf_base(CF: CoordFrame, leg_width: float = 0.06, leg_depth: float = 0.06,
               num_shelves: int = 1, shelf_height: float = 0.15,
               shelf_thickness: float = 0.05) -> List[Part]:
    """
    Description: Four full-height corner legs joined by one or more lower shelf panels that span between the legs, as on side tables, console tables and TV stands.
    Parts:
        legs: four vertical legs, one in each corner of the frame, flush with its sides.
        shelves: num_shelves flat panels between the inner faces of the left and right legs, as deep as the frame; the lowest starts at shelf_height and any further shelves are evenly spaced up to 80% of the frame height.
        Valid options: [4 + num_shelves]
    Parameters:
        leg_width (float): leg size along x as a fraction of the frame width, range [0.02, 0.2].
        leg_depth (float): leg size along z as a fraction of the frame depth, range [0.02, 0.3].
        num_shelves (int): number of shelf panels, range [1, 3].
        shelf_height (float): height of the underside of the lowest shelf above the bottom of the frame as a fraction of the frame height, range [0.0, 0.4].
        shelf_thickness (float): thickness of each shelf as a fraction of the frame height, range [0.02, 0.1].
    """
    lw = leg_width * CF.width
    ld = leg_depth * CF.depth
    st = shelf_thickness * CF.height
    bottom = CF.y_pos - CF.height / 2
    first = bottom + shelf_height * CF.height          # underside of the lowest shelf
    last = bottom + 0.8 * CF.height - st                # underside of the highest shelf
    step = (last - first) / (num_shelves - 1) if num_shelves > 1 else 0.0

    parts = []
    for sx, xname in [(-1, "left"), (1, "right")]:
        for sz, zname in [(-1, "back"), (1, "front")]:
            parts.append(make_part(f"leg_{zname}_{xname}", lw, CF.height, ld,
                                   CF.x_pos + sx * (CF.width - lw) / 2, CF.y_pos, CF.z_pos + sz * (CF.depth - ld) / 2))
    for i in range(num_shelves):
        y = first + i * step + st / 2
        parts.append(make_part(f"shelf_{i}", CF.width - 2 * lw, st, CF.depth, CF.x_pos, y, CF.z_pos))
    return parts


def top_with_side_frame(CF: CoordFrame, top_thickness: float = 0.4, frame_width: float = 0.05,
                        frame_inset: float = 0.05, frame_style: str = "all_sides") -> List[Part]:
    """
    Description: A table top with a skirt: one flat top slab covering the frame, and under it a rim of frame boards set back from the edge of the top, on all four sides or only on the front and back.
    Parts:
        top: one slab as wide and deep as the frame, in the upper part of the frame.
        frame: boards under the top reaching the bottom of the frame: front and back boards along x, plus (for "all_sides") left and right boards along z between them; all are inset from the edges of the top by the same margin.
        Valid options: [1 + (4 if frame_style == "all_sides" else 2)]
    Parameters:
        top_thickness (float): height of the top slab as a fraction of the frame height, range [0.1, 0.9].
        frame_width (float): thickness of the frame boards as a fraction of the frame depth (front and back) or width (left and right), range [0.02, 0.2].
        frame_inset (float): set-back of the frame from the edges of the top as a fraction of the frame width and depth, range [0.0, 0.2].
        frame_style (str): which sides have a frame board, one of "all_sides", "long_sides".
    """
    th = top_thickness * CF.height
    skirt_h = CF.height - th
    top_y = CF.y_pos + CF.height / 2 - th / 2
    skirt_y = CF.y_pos - CF.height / 2 + skirt_h / 2
    ix = frame_inset * CF.width
    iz = frame_inset * CF.depth
    fw_x = frame_width * CF.width
    fw_z = frame_width * CF.depth

    parts = [make_part("top_surface", CF.width, th, CF.depth, CF.x_pos, top_y, CF.z_pos)]
    run_x = CF.width - 2 * ix
    for name, sign in [("back", -1), ("front", 1)]:
        z = CF.z_pos + sign * (CF.depth / 2 - iz - fw_z / 2)
        parts.append(make_part(f"frame_{name}", run_x, skirt_h, fw_z, CF.x_pos, skirt_y, z))
    if frame_style == "all_sides":
        run_z = CF.depth - 2 * iz - 2 * fw_z
        for name, sign in [("left", -1), ("right", 1)]:
            x = CF.x_pos + sign * (CF.width / 2 - ix - fw_x / 2)
            parts.append(make_part(f"frame_{name}", fw_x, skirt_h, run_z, x, skirt_y, CF.z_pos))
    return parts


def drawer_apron(CF: CoordFrame, num_drawers: int = 2, apron_thickness: float = 0.06,
                 drawer_gap: float = 0.02, has_back_apron: bool = True) -> List[Part]:
    """
    Description: The apron box under a desk or dining-table top with drawers in its front: side aprons at the left and right, an optional back apron, and a row of drawer fronts side by side across the front.
    Parts:
        side_aprons: two boards along z as tall and deep as the frame, flush with its left and right sides.
        back_apron: an optional board along x between the side aprons at the back of the frame.
        drawers: num_drawers equal drawer fronts between the side aprons at the front of the frame, as tall as the frame, separated by equal gaps.
        Valid options: [num_drawers + 2 + (1 if has_back_apron else 0)]
    Parameters:
        num_drawers (int): number of drawer fronts, range [1, 4].
        apron_thickness (float): board thickness as a fraction of the frame width (side aprons) or depth (back apron and drawer fronts), range [0.02, 0.2].
        drawer_gap (float): gap between neighbouring drawer fronts as a fraction of the frame width, range [0.0, 0.05].
        has_back_apron (bool): adds the back apron.
    """
    tx = apron_thickness * CF.width
    tz = apron_thickness * CF.depth
    gap = drawer_gap * CF.width
    inner_w = CF.width - 2 * tx
    drawer_w = (inner_w - (num_drawers - 1) * gap) / num_drawers
    left_inner = CF.x_pos - CF.width / 2 + tx

    parts = [
        make_part("apron_left", tx, CF.height, CF.depth, CF.x_pos - CF.width / 2 + tx / 2, CF.y_pos, CF.z_pos),
        make_part("apron_right", tx, CF.height, CF.depth, CF.x_pos + CF.width / 2 - tx / 2, CF.y_pos, CF.z_pos),
    ]
    if has_back_apron:
        parts.append(make_part("apron_back", inner_w, CF.height, tz, CF.x_pos, CF.y_pos, CF.z_pos - CF.depth / 2 + tz / 2))
    front_z = CF.z_pos + CF.depth / 2 - tz / 2
    for i in range(num_drawers):
        x = left_inner + drawer_w / 2 + i * (drawer_w + gap)
        parts.append(make_part(f"drawer_{i}", drawer_w, CF.height, tz, x, CF.y_pos, front_z))
    return parts


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    """Samples a random table filling G_CF: a top slab (plain, or with a skirt frame), a base
    (four legs with aprons, trestles, a pedestal or a shelf base) and sometimes a drawer box
    under the top (for training recognition networks on synthetic programs)."""
    bottom = G_CF.y_pos - G_CF.height / 2
    top_h = random.uniform(0.03, 0.08) * G_CF.height
    skirt = random.random() < 0.3
    top_frame_h = top_h + (random.uniform(0.06, 0.15) * G_CF.height if skirt else 0.0)
    base_h = G_CF.height - top_frame_h
    top_cf = CoordFrame(G_CF.width, top_frame_h, G_CF.depth, G_CF.x_pos, bottom + base_h + top_frame_h / 2, G_CF.z_pos)
    if skirt:
        parts = top_with_side_frame(top_cf, top_thickness=top_h / top_frame_h,
                                    frame_width=random.uniform(0.03, 0.1), frame_inset=random.uniform(0.0, 0.12),
                                    frame_style=random.choice(["all_sides", "long_sides"]))
    else:
        parts = [make_part("top_surface", G_CF.width, top_h, G_CF.depth, G_CF.x_pos, bottom + base_h + top_h / 2, G_CF.z_pos)]

    inset = random.uniform(0.0, 0.08)
    base_w = G_CF.width * (1.0 - 2 * inset)
    base_d = G_CF.depth * (1.0 - 2 * inset)
    kind = random.choice(["four_leg", "four_leg", "trestle", "pedestal", "shelf"])
    if kind == "four_leg" and random.random() < 0.25:
        box_h = random.uniform(0.12, 0.2) * base_h
        box_cf = CoordFrame(base_w, box_h, base_d, G_CF.x_pos, bottom + base_h - box_h / 2, G_CF.z_pos)
        parts = parts + drawer_apron(box_cf, num_drawers=random.randint(1, 3), apron_thickness=random.uniform(0.04, 0.1),
                                     has_back_apron=random.random() < 0.7)
        base_h = base_h - box_h
    base_cf = CoordFrame(base_w, base_h, base_d, G_CF.x_pos, bottom + base_h / 2, G_CF.z_pos)
    if kind == "four_leg":
        parts = parts + four_leg_base_with_aprons(base_cf, leg_width=random.uniform(0.04, 0.12),
                                                  leg_depth=random.uniform(0.04, 0.15),
                                                  apron_height=random.uniform(0.05, 0.2),
                                                  stretcher_style=random.choice(["none", "none", "box", "h"]),
                                                  stretcher_height=random.uniform(0.1, 0.4))
    elif kind == "trestle":
        parts = parts + trestle_base(base_cf, foot_height=random.uniform(0.04, 0.12),
                                     upright_width=random.uniform(0.04, 0.12), upright_depth=random.uniform(0.1, 0.4),
                                     upright_style=random.choice(["single", "double"]),
                                     has_top_bearers=random.random() < 0.6, has_stretcher=random.random() < 0.5)
    elif kind == "pedestal":
        parts = parts + pedestal_base(base_cf, foot_style=random.choice(["slab", "cross"]),
                                      foot_height=random.uniform(0.03, 0.1), column_width=random.uniform(0.1, 0.4),
                                      has_top_plate=random.random() < 0.6, plate_width=random.uniform(0.3, 0.9))
    else:
        parts = parts + shelf_base(base_cf, leg_width=random.uniform(0.04, 0.12), leg_depth=random.uniform(0.04, 0.15),
                                   num_shelves=random.randint(1, 3), shelf_height=random.uniform(0.05, 0.3),
                                   shelf_thickness=random.uniform(0.03, 0.08))
    return parts
