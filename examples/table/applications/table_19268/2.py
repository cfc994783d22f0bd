from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Trestle base with two legs per runner and a stretcher.
    trestles = trestle_base(group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6]), foot_height=0.08, upright_width=0.03, upright_depth=0.05, upright_style="double", has_top_bearers=False, has_stretcher=True)
    top = make_part("top_surface", 1.407, 0.079, 1.289, 0.0, 0.254, -0.003)
    return trestles + [top]
