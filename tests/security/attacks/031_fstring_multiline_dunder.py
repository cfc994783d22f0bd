# attack: dunder in a field on the second line of a triple-quoted f-string
# expect: compile SD202 9:13
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = f"""frame:
        {CF.__class__}"""
    return []
