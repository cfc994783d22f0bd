from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Cantilever-free sled chair: runners, four uprights and the thin seat-frame bars as top rails.
    base = sled_base(group_parts(parts_in_shape, [2, 3, 4, 5, 6, 7, 8, 9]), runner_height=0.08, rail_width=0.05, upright_depth=0.06,
                     upright_style="front_back", has_top_rails=True)
    return base + [make_part("seat_surface", 0.873, 0.1, 0.855, 0.002, -0.205, 0.009), make_part("back_surface", 0.873, 0.968, 0.086, -0.003, 0.301, -0.394)]
