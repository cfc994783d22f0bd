# benign: 60 nested abs() calls and 40 nested parentheses (legal depth)
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    w = abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(abs(-CF.width))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))
    h = ((((((((((((((((((((((((((((((((((((((((CF.height / 2))))))))))))))))))))))))))))))))))))))))
    return [make_part("box", w, h, CF.depth, CF.x_pos, CF.y_pos, CF.z_pos)]
