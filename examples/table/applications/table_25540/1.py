from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Apron box under the top (side, back and front aprons); legs and stretchers as parts.
    apron_cf = group_parts(parts_in_shape, [2, 3, 6, 11])
    apron_box = drawer_apron(apron_cf, num_drawers=1, apron_thickness=0.04, drawer_gap=0.0, has_back_apron=True)
    others = [
        make_part("top_surface", 1.321, 0.039, 1.331, 0.0, 0.329, 0.0),
        make_part("base_stretcher", 1.06, 0.043, 0.089, 0.0, -0.188, 0.0),
        make_part("leg", 0.084, 0.696, 0.089, -0.564, 0.0, -0.563),
        make_part("base_stretcher", 0.043, 0.089, 1.046, -0.543, -0.209, 0.0),
        make_part("base_connector", 0.089, 0.043, 1.099, -0.486, 0.325, 0.0),
        make_part("leg", 0.084, 0.696, 0.089, -0.564, 0.0, 0.563),
        make_part("leg", 0.084, 0.696, 0.089, 0.564, 0.0, -0.563),
        make_part("base_stretcher", 0.043, 0.089, 1.046, 0.543, -0.209, 0.0),
        make_part("base_connector", 0.089, 0.043, 1.099, 0.486, 0.325, 0.0),
        make_part("leg", 0.084, 0.696, 0.089, 0.564, 0.0, 0.563),
    ]
    return apron_box + others
