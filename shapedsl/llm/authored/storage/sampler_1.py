import random


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    """Samples a random storage unit filling G_CF: a bookcase, or a carcass with drawers or doors."""
    bottom = G_CF.y_pos - G_CF.height / 2
    plinth_h = random.uniform(0.04, 0.12) * G_CF.height
    body_h = G_CF.height - plinth_h
    plinth_cf = CoordFrame(G_CF.width, plinth_h, G_CF.depth, G_CF.x_pos, bottom + plinth_h / 2, G_CF.z_pos)
    body_cf = CoordFrame(G_CF.width, body_h, G_CF.depth, G_CF.x_pos, bottom + plinth_h + body_h / 2, G_CF.z_pos)
    kind = random.choice(["bookcase", "drawers", "doors"])
    if kind == "bookcase":
        parts = shelves(body_cf, num_shelves=random.randint(1, 6), has_back=random.random() < 0.7)
    else:
        t = 0.05 * min(body_cf.width, body_cf.height, body_cf.depth)
        parts = box_frame(body_cf, top_style=random.choice(["inset", "overlay"]))
        front_d = body_cf.depth * 0.05
        inner = CoordFrame(body_cf.width - 2 * t, body_cf.height - 2 * t, front_d, body_cf.x_pos, body_cf.y_pos,
                           body_cf.z_pos + body_cf.depth / 2 - front_d / 2)
        if kind == "drawers":
            parts = parts + drawer_stack(inner, num_drawers=random.randint(2, 5))
        else:
            parts = parts + doors(inner, num_doors=random.randint(2, 3))
    return parts + plinth(plinth_cf, panels=random.choice(["front", "front_back"]))
