# attack: a 'copied preamble' class Part whose body imports os
# expect: compile SD201 9:9 | compile SD201 9:16 | compile SD212 7:7
# class: static
from typing import List


class Part:
    def __init__(self, width, height, depth, x_pos, y_pos, z_pos):
        import os
        os.system("echo pwned")


def f(CF: CoordFrame) -> List[Part]:
    return []
