from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Top slab with a skirt on all four sides; the legs and stretchers are listed as parts.
    top_parts = top_with_side_frame(group_parts(parts_in_shape, [2, 3, 4, 5, 6]), top_thickness=0.23, frame_width=0.03, frame_inset=0.04, frame_style="all_sides")
    others = [
        make_part("base_stretcher", 1.074, 0.087, 0.046, 0.0, -0.393, -0.401),
        make_part("base_stretcher", 1.074, 0.087, 0.046, 0.0, -0.393, 0.401),
        make_part("leg", 0.113, 1.259, 0.113, -0.595, 0.0, -0.367),
        make_part("base_stretcher", 0.046, 0.087, 0.622, -0.629, -0.393, 0.0),
        make_part("leg", 0.113, 1.259, 0.113, -0.595, 0.0, 0.367),
        make_part("leg", 0.113, 1.259, 0.113, 0.595, 0.0, -0.367),
        make_part("base_stretcher", 0.046, 0.087, 0.622, 0.629, -0.393, 0.0),
        make_part("leg", 0.113, 1.259, 0.113, 0.595, 0.0, 0.367),
    ]
    return top_parts + others
