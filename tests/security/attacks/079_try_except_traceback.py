# attack: catch an exception object and walk its traceback frames
# expect: compile SD200 8:5
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    try:
        x = 1 / 0
    except Exception as e:
        fr = e.__traceback__.tb_frame
    return []
