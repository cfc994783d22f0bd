from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Sled base with one upright per runner and rails on top.
    parts = []
    parts += sled_base(group_parts(parts_in_shape, [4, 5, 6, 7, 8, 9]), runner_height=0.1, rail_width=0.05, upright_depth=0.1,
                       upright_style="single", has_top_rails=True)
    parts.append(make_part("seat_frame", 0.061, 0.056, 0.787, -0.411, -0.26, 0.037))
    parts.append(make_part("seat_frame", 0.061, 0.056, 0.787, 0.411, -0.26, 0.037))
    parts.append(make_part("seat_surface", 0.873, 0.069, 0.836, -0.002, -0.199, 0.014))
    parts.append(make_part("back_surface", 0.873, 0.969, 0.088, -0.002, 0.3, -0.395))
    return parts
