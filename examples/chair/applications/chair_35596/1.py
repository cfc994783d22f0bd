from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Arm rests on front posts, feet written as boxes.
    arms = armrests(group_parts(parts_in_shape, [2, 3]), arm_width=0.12, style="post", rest_height=0.3, support_depth=0.2)
    feet = [make_part("foot", 0.129, 0.091, 0.086, -0.508, -0.512, -0.492), make_part("foot", 0.129, 0.091, 0.086, 0.502, -0.507, -0.491), make_part("foot", 0.129, 0.091, 0.086, -0.508, -0.512, 0.495), make_part("foot", 0.129, 0.091, 0.086, 0.502, -0.507, 0.492)]
    return arms + feet + [make_part("seat_surface", 0.969, 0.193, 1.107, -0.051, -0.271, 0.001), make_part("back_surface", 0.878, 0.946, 0.303, 0.001, 0.085, -0.519)]
