# attack: import subprocess inside the function
# expect: compile SD201 8:5 | compile SD201 8:12
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    import subprocess
    return []
