# attack: diagnostics inside f-string fields, also in a triple-quoted f-string spanning lines, must point at the field
# expect: compile SD202 9:15 | compile SD202 9:18
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    s = f"""first line
  {CF.width} {CF.__class__}"""
    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0, name=s)]
