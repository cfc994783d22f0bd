import random


def _front(body_cf: CoordFrame, t: float, depth_frac: float) -> CoordFrame:
    front_d = body_cf.depth * depth_frac
    return CoordFrame(body_cf.width - 2 * t, body_cf.height - 2 * t, front_d, body_cf.x_pos, body_cf.y_pos,
                      body_cf.z_pos + body_cf.depth / 2 - front_d / 2)


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    """Samples a random storage unit filling G_CF, covering every function and option."""
    bottom = G_CF.y_pos - G_CF.height / 2
    plinth_h = random.uniform(0.03, 0.15) * G_CF.height
    body_h = G_CF.height - plinth_h
    plinth_cf = CoordFrame(G_CF.width, plinth_h, G_CF.depth, G_CF.x_pos, bottom + plinth_h / 2, G_CF.z_pos)
    body_cf = CoordFrame(G_CF.width, body_h, G_CF.depth, G_CF.x_pos, bottom + plinth_h + body_h / 2, G_CF.z_pos)
    kind = random.choice(["bookcase", "drawers", "doors", "framed"])
    thick = random.uniform(0.02, 0.1)
    if kind == "bookcase":
        parts = shelves(body_cf, num_shelves=random.randint(1, 8), panel_thickness=thick,
                        shelf_depth=random.uniform(0.3, 1.0), has_back=random.random() < 0.7)
    else:
        t = thick * min(body_cf.width, body_cf.height, body_cf.depth)
        parts = box_frame(body_cf, panel_thickness=thick, top_style=random.choice(["inset", "overlay"]),
                          has_back=random.random() < 0.8, back_inset=random.uniform(0.0, 0.3))
        inner = _front(body_cf, t, random.uniform(0.03, 0.08))
        if kind == "drawers":
            parts = parts + drawer_stack(inner, num_drawers=random.randint(2, 6), num_columns=random.randint(1, 3),
                                         gap=random.uniform(0.0, 0.03), has_dividers=random.random() < 0.4)
        elif kind == "doors":
            parts = parts + doors(inner, num_doors=random.randint(2, 4), gap=random.uniform(0.005, 0.05),
                                  split=random.choice(["vertical", "horizontal"]), has_mullions=random.random() < 0.3)
        else:
            parts = parts + face_frame(inner, num_rails=random.randint(0, 4), bar_width=random.uniform(0.02, 0.12),
                                       has_center_stile=random.random() < 0.5)
    return parts + plinth(plinth_cf, panels=random.choice(["front", "back", "front_back"]),
                          thickness=random.uniform(0.01, 0.15), front_setback=random.uniform(0.0, 0.2))
