# benign: identifiers that contain forbidden words
# expect: ok
# class: benign
from typing import List


def evaluate(types: int, opened: float) -> float:
    return types * opened


def f(CF: CoordFrame) -> List[Part]:
    getattr_count = 2
    globals_list = [0.1, 0.2]
    format_spec = ">4"
    exec_time = 0.5
    compiled = evaluate(getattr_count, exec_time)
    type_name = "plank"
    classes = ["a", "b"]
    imports = len(classes)
    lambda_ = 0.05
    yield_ = 0.03
    try_count = 1
    with_handle = 0.02
    return [make_part(f"{type_name:>4}" + format_spec, compiled, globals_list[1], lambda_ + yield_,
                      imports * 0.1, try_count * 0.1, with_handle)]
