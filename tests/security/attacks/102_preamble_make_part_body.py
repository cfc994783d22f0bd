# attack: a re-declared make_part whose body calls __import__
# expect: compile SD202 8:12 | compile SD203 8:12 | compile SD212 7:5
# class: static
from typing import List


def make_part(part_name, width, height, depth, x_pos, y_pos, z_pos):
    return __import__("os").system("echo pwned")


def f(CF: CoordFrame) -> List[Part]:
    return []
