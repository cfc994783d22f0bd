# benign: 40 helpers calling each other, under the call-depth limit
# expect: ok
# class: benign
from typing import List


def h0(n: float) -> float:
    return h1(n) + 0.001


def h1(n: float) -> float:
    return h2(n) + 0.001


def h2(n: float) -> float:
    return h3(n) + 0.001


def h3(n: float) -> float:
    return h4(n) + 0.001


def h4(n: float) -> float:
    return h5(n) + 0.001


def h5(n: float) -> float:
    return h6(n) + 0.001


def h6(n: float) -> float:
    return h7(n) + 0.001


def h7(n: float) -> float:
    return h8(n) + 0.001


def h8(n: float) -> float:
    return h9(n) + 0.001


def h9(n: float) -> float:
    return h10(n) + 0.001


def h10(n: float) -> float:
    return h11(n) + 0.001


def h11(n: float) -> float:
    return h12(n) + 0.001


def h12(n: float) -> float:
    return h13(n) + 0.001


def h13(n: float) -> float:
    return h14(n) + 0.001


def h14(n: float) -> float:
    return h15(n) + 0.001


def h15(n: float) -> float:
    return h16(n) + 0.001


def h16(n: float) -> float:
    return h17(n) + 0.001


def h17(n: float) -> float:
    return h18(n) + 0.001


def h18(n: float) -> float:
    return h19(n) + 0.001


def h19(n: float) -> float:
    return h20(n) + 0.001


def h20(n: float) -> float:
    return h21(n) + 0.001


def h21(n: float) -> float:
    return h22(n) + 0.001


def h22(n: float) -> float:
    return h23(n) + 0.001


def h23(n: float) -> float:
    return h24(n) + 0.001


def h24(n: float) -> float:
    return h25(n) + 0.001


def h25(n: float) -> float:
    return h26(n) + 0.001


def h26(n: float) -> float:
    return h27(n) + 0.001


def h27(n: float) -> float:
    return h28(n) + 0.001


def h28(n: float) -> float:
    return h29(n) + 0.001


def h29(n: float) -> float:
    return h30(n) + 0.001


def h30(n: float) -> float:
    return h31(n) + 0.001


def h31(n: float) -> float:
    return h32(n) + 0.001


def h32(n: float) -> float:
    return h33(n) + 0.001


def h33(n: float) -> float:
    return h34(n) + 0.001


def h34(n: float) -> float:
    return h35(n) + 0.001


def h35(n: float) -> float:
    return h36(n) + 0.001


def h36(n: float) -> float:
    return h37(n) + 0.001


def h37(n: float) -> float:
    return h38(n) + 0.001


def h38(n: float) -> float:
    return h39(n) + 0.001


def h39(n: float) -> float:
    return h40(n) + 0.001


def h40(n: float) -> float:
    return n


def f(CF: CoordFrame) -> List[Part]:
    return [make_part("chain", h0(0.1), 0.1, 0.1, 0.0, 0.0, 0.0)]
