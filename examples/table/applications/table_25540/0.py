from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Square table: four legs, aprons and an H stretcher; two inner runners under the top are separate.
    base = four_leg_base_with_aprons(group_parts(parts_in_shape, [1, 2, 3, 4, 5, 6, 8, 9, 10, 11, 13]), leg_width=0.07, leg_depth=0.07, apron_height=0.12, stretcher_style="h", stretcher_height=0.2)
    others = [
        make_part("top_surface", 1.321, 0.039, 1.331, 0.0, 0.329, 0.0),
        make_part("base_connector", 0.089, 0.043, 1.099, -0.486, 0.325, 0.0),
        make_part("base_connector", 0.089, 0.043, 1.099, 0.486, 0.325, 0.0),
    ]
    return base + others
