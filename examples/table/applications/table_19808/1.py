from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Top with a skirt of four frame boards; legs and stretchers are given explicitly.
    top_cf = group_parts(parts_in_shape, [2, 3, 4, 5, 6])
    top_parts = top_with_side_frame(top_cf, top_thickness=0.5, frame_width=0.02, frame_inset=0.0, frame_style="all_sides")
    others = [
        make_part("base_stretcher", 1.588, 0.028, 0.028, 0.0, -0.3, -0.19),
        make_part("base_stretcher", 1.588, 0.028, 0.028, 0.0, -0.3, 0.19),
        make_part("leg", 0.036, 1.044, 0.036, -0.808, 0.0, -0.192),
        make_part("base_stretcher", 0.028, 0.028, 0.349, -0.808, -0.3, 0.002),
        make_part("leg", 0.036, 1.044, 0.036, -0.808, 0.0, 0.192),
        make_part("leg", 0.036, 1.044, 0.036, 0.808, 0.0, -0.192),
        make_part("base_stretcher", 0.028, 0.028, 0.349, 0.808, -0.3, 0.002),
        make_part("leg", 0.036, 1.044, 0.036, 0.808, 0.0, 0.192),
    ]
    return top_parts + others
