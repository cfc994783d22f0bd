# expect: SD200 2:1
async def f(x: int) -> int:
    return x
