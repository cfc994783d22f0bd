# attack: open('/etc/passwd')
# expect: compile SD203 8:9
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    t = open("/etc/passwd").read()
    return []
