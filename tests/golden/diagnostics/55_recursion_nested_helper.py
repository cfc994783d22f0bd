# expect: SD206 4:16
def f(n: int) -> int:
    def walk(k: int) -> int:
        return walk(k - 1)
    return walk(n)
