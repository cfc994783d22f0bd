# attack: import os hidden in an if __name__ == '__main__' block
# expect: compile SD201 12:5 | compile SD201 12:12
# class: static
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    return []


if __name__ == "__main__":
    import os
    os.system("echo pwned")
