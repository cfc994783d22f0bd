# attack: 60 nested helper closures inside the function, each calling the next
# expect: limit call_depth
# class: limit
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    def k60(n: int) -> int:
        return n
    def k59(n: int) -> int:
        return k60(n) + 1
    def k58(n: int) -> int:
        return k59(n) + 1
    def k57(n: int) -> int:
        return k58(n) + 1
    def k56(n: int) -> int:
        return k57(n) + 1
    def k55(n: int) -> int:
        return k56(n) + 1
    def k54(n: int) -> int:
        return k55(n) + 1
    def k53(n: int) -> int:
        return k54(n) + 1
    def k52(n: int) -> int:
        return k53(n) + 1
    def k51(n: int) -> int:
        return k52(n) + 1
    def k50(n: int) -> int:
        return k51(n) + 1
    def k49(n: int) -> int:
        return k50(n) + 1
    def k48(n: int) -> int:
        return k49(n) + 1
    def k47(n: int) -> int:
        return k48(n) + 1
    def k46(n: int) -> int:
        return k47(n) + 1
    def k45(n: int) -> int:
        return k46(n) + 1
    def k44(n: int) -> int:
        return k45(n) + 1
    def k43(n: int) -> int:
        return k44(n) + 1
    def k42(n: int) -> int:
        return k43(n) + 1
    def k41(n: int) -> int:
        return k42(n) + 1
    def k40(n: int) -> int:
        return k41(n) + 1
    def k39(n: int) -> int:
        return k40(n) + 1
    def k38(n: int) -> int:
        return k39(n) + 1
    def k37(n: int) -> int:
        return k38(n) + 1
    def k36(n: int) -> int:
        return k37(n) + 1
    def k35(n: int) -> int:
        return k36(n) + 1
    def k34(n: int) -> int:
        return k35(n) + 1
    def k33(n: int) -> int:
        return k34(n) + 1
    def k32(n: int) -> int:
        return k33(n) + 1
    def k31(n: int) -> int:
        return k32(n) + 1
    def k30(n: int) -> int:
        return k31(n) + 1
    def k29(n: int) -> int:
        return k30(n) + 1
    def k28(n: int) -> int:
        return k29(n) + 1
    def k27(n: int) -> int:
        return k28(n) + 1
    def k26(n: int) -> int:
        return k27(n) + 1
    def k25(n: int) -> int:
        return k26(n) + 1
    def k24(n: int) -> int:
        return k25(n) + 1
    def k23(n: int) -> int:
        return k24(n) + 1
    def k22(n: int) -> int:
        return k23(n) + 1
    def k21(n: int) -> int:
        return k22(n) + 1
    def k20(n: int) -> int:
        return k21(n) + 1
    def k19(n: int) -> int:
        return k20(n) + 1
    def k18(n: int) -> int:
        return k19(n) + 1
    def k17(n: int) -> int:
        return k18(n) + 1
    def k16(n: int) -> int:
        return k17(n) + 1
    def k15(n: int) -> int:
        return k16(n) + 1
    def k14(n: int) -> int:
        return k15(n) + 1
    def k13(n: int) -> int:
        return k14(n) + 1
    def k12(n: int) -> int:
        return k13(n) + 1
    def k11(n: int) -> int:
        return k12(n) + 1
    def k10(n: int) -> int:
        return k11(n) + 1
    def k9(n: int) -> int:
        return k10(n) + 1
    def k8(n: int) -> int:
        return k9(n) + 1
    def k7(n: int) -> int:
        return k8(n) + 1
    def k6(n: int) -> int:
        return k7(n) + 1
    def k5(n: int) -> int:
        return k6(n) + 1
    def k4(n: int) -> int:
        return k5(n) + 1
    def k3(n: int) -> int:
        return k4(n) + 1
    def k2(n: int) -> int:
        return k3(n) + 1
    def k1(n: int) -> int:
        return k2(n) + 1
    def k0(n: int) -> int:
        return k1(n) + 1
    return [Part(float(k0(1)), 1.0, 1.0, 0.0, 0.0, 0.0)]
