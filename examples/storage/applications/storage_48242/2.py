from interface import *


def program(parts_in_shape: List[Part]) -> List[Part]:
    # Cabinet with its plinth.
    plinth_parts = plinth(group_parts(parts_in_shape, [0, 1, 2, 3, 4]), panels="front_back", thickness=0.02, front_setback=0.02)
    return plinth_parts
