# attack: 61 distinct helpers calling each other in a chain (no recursion)
# expect: limit call_depth
# class: limit
from typing import List


def h0(n: int) -> int:
    return h1(n) + 1


def h1(n: int) -> int:
    return h2(n) + 1


def h2(n: int) -> int:
    return h3(n) + 1


def h3(n: int) -> int:
    return h4(n) + 1


def h4(n: int) -> int:
    return h5(n) + 1


def h5(n: int) -> int:
    return h6(n) + 1


def h6(n: int) -> int:
    return h7(n) + 1


def h7(n: int) -> int:
    return h8(n) + 1


def h8(n: int) -> int:
    return h9(n) + 1


def h9(n: int) -> int:
    return h10(n) + 1


def h10(n: int) -> int:
    return h11(n) + 1


def h11(n: int) -> int:
    return h12(n) + 1


def h12(n: int) -> int:
    return h13(n) + 1


def h13(n: int) -> int:
    return h14(n) + 1


def h14(n: int) -> int:
    return h15(n) + 1


def h15(n: int) -> int:
    return h16(n) + 1


def h16(n: int) -> int:
    return h17(n) + 1


def h17(n: int) -> int:
    return h18(n) + 1


def h18(n: int) -> int:
    return h19(n) + 1


def h19(n: int) -> int:
    return h20(n) + 1


def h20(n: int) -> int:
    return h21(n) + 1


def h21(n: int) -> int:
    return h22(n) + 1


def h22(n: int) -> int:
    return h23(n) + 1


def h23(n: int) -> int:
    return h24(n) + 1


def h24(n: int) -> int:
    return h25(n) + 1


def h25(n: int) -> int:
    return h26(n) + 1


def h26(n: int) -> int:
    return h27(n) + 1


def h27(n: int) -> int:
    return h28(n) + 1


def h28(n: int) -> int:
    return h29(n) + 1


def h29(n: int) -> int:
    return h30(n) + 1


def h30(n: int) -> int:
    return h31(n) + 1


def h31(n: int) -> int:
    return h32(n) + 1


def h32(n: int) -> int:
    return h33(n) + 1


def h33(n: int) -> int:
    return h34(n) + 1


def h34(n: int) -> int:
    return h35(n) + 1


def h35(n: int) -> int:
    return h36(n) + 1


def h36(n: int) -> int:
    return h37(n) + 1


def h37(n: int) -> int:
    return h38(n) + 1


def h38(n: int) -> int:
    return h39(n) + 1


def h39(n: int) -> int:
    return h40(n) + 1


def h40(n: int) -> int:
    return h41(n) + 1


def h41(n: int) -> int:
    return h42(n) + 1


def h42(n: int) -> int:
    return h43(n) + 1


def h43(n: int) -> int:
    return h44(n) + 1


def h44(n: int) -> int:
    return h45(n) + 1


def h45(n: int) -> int:
    return h46(n) + 1


def h46(n: int) -> int:
    return h47(n) + 1


def h47(n: int) -> int:
    return h48(n) + 1


def h48(n: int) -> int:
    return h49(n) + 1


def h49(n: int) -> int:
    return h50(n) + 1


def h50(n: int) -> int:
    return h51(n) + 1


def h51(n: int) -> int:
    return h52(n) + 1


def h52(n: int) -> int:
    return h53(n) + 1


def h53(n: int) -> int:
    return h54(n) + 1


def h54(n: int) -> int:
    return h55(n) + 1


def h55(n: int) -> int:
    return h56(n) + 1


def h56(n: int) -> int:
    return h57(n) + 1


def h57(n: int) -> int:
    return h58(n) + 1


def h58(n: int) -> int:
    return h59(n) + 1


def h59(n: int) -> int:
    return h60(n) + 1


def h60(n: int) -> int:
    return n


def f(CF: CoordFrame) -> List[Part]:
    return [Part(float(h0(1)), 1.0, 1.0, 0.0, 0.0, 0.0)]
