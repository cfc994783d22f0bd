"""Random LLM-style shape library functions for the three-way differential fuzzer.

Each program is one library function ``f(CF, w, n, flag, style)`` written the way LLMs write
ShapeLib code: frame arithmetic, option tables (dict literals, ``dict.get``), if/elif chains
over an enum (sometimes without ``else``), loops that append parts, names bound on one branch,
``in`` over literal tuples, chained comparisons, ``math`` calls (with keywords too), ``round``,
``min``/``max``/``sum`` over generators, f-string part names, tuple unpacking, ``extend`` and
``+=`` on lists.  Operations that may raise (division, ``math.log``, indexing) are generated on
purpose: the outcome (parts or which exception) is what the paths must agree on.
"""
from __future__ import annotations

import random

PARAMS = ('w: float = 0.5, n: int = 2, flag: bool = False, style: str = "a"')
STYLES = ("a", "b", "c")
DOC = ('    """Fuzzed part.\n    Parameters:\n        w (float): a fraction, range [0.1, 0.9].\n'
       '        n (int): a count, range [0, 4].\n        flag (bool): a switch.\n'
       '        style (str): the variant, one of "a", "b", "c".\n    """\n')


def _nonpositive_literal(expr: str) -> bool:
    try:
        return float(expr.replace("(", "").replace(")", "")) <= 0
    except ValueError:
        return False


class Gen:
    def __init__(self, rng: random.Random):
        self.rng = rng
        self.floats = ["w", "CF.width", "CF.height", "CF.depth", "CF.x_pos"]
        self.ints = ["n"]
        self.lines: list[str] = []
        self.maybe: list[str] = []          # names bound on one branch only
        self.k = 0

    def fresh(self, stem: str) -> str:
        self.k += 1
        return f"{stem}{self.k}"

    # ------------------------------------------------------------ expressions
    def const(self) -> str:
        return self.rng.choice(["0.5", "2.0", "0.25", "1.5", "3", "0", "1", "-1", "0.1", "-0.0", "2"])

    def fexpr(self, d: int = 0) -> str:
        r = self.rng.random()
        if d > 2 or r < 0.3:
            pool = self.floats + self.ints + [self.const()] + (self.maybe if self.rng.random() < 0.15 else [])
            return self.rng.choice(pool)
        a, b = self.fexpr(d + 1), self.fexpr(d + 1)
        pick = self.rng.randrange(16)
        if pick < 6:
            return f"({a} {self.rng.choice(['+', '-', '*', '/', '*', '+'])} {b})"
        if pick == 6:
            return f"({a} // {b})" if self.rng.random() < 0.5 else f"({a} % {b})"
        if pick == 7:
            return f"{self.rng.choice(['max', 'min'])}({a}, {b})"
        if pick == 8:
            return f"abs({a})"
        if pick == 9:
            fn = self.rng.choice(["sqrt", "sin", "cos", "log", "floor", "ceil", "exp", "atan2", "hypot",
                                  "copysign", "radians", "log10", "fabs"])
            two = fn in ("atan2", "hypot", "copysign")
            return f"math.{fn}({a}, {b})" if two else f"math.{fn}({a})"
        if pick == 10:
            return f"round({a}, {self.rng.choice([1, 2, 3])})" if self.rng.random() < 0.5 else f"round({a})"
        if pick == 11:
            return f"({a} if {self.cond(d + 1)} else {b})"
        if pick == 12:
            return f"-{a}"
        if pick == 13:
            return f"int({a})" if self.rng.random() < 0.5 else f"float({a})"
        if pick == 14:
            # a negative base to a fractional power is complex in CPython, an error here (on purpose)
            e = self.rng.choice(['2', '0.5', '3', '-1', 'n'])
            return f"(abs({a}) ** 0.5)" if e == "0.5" else f"({a} ** {e})"
        return f"TABLE[style]" if self.rng.random() < 0.5 else f"SIZES.get(style, {a})"

    def iexpr(self) -> str:
        a = self.rng.choice(self.ints + ["1", "2", "3", "0"])
        b = self.rng.choice(self.ints + ["1", "2", "3", "0", "3037000500", "35"])
        return self.rng.choice([a, f"({a} + {b})", f"({a} * {b})", f"({a} // {b})", f"({a} - {b})",
                                f"max({a}, {b})", f"({a} ** 2)", f"int({self.fexpr(2)})", f"len(parts)"])

    def cond(self, d: int = 0) -> str:
        pick = self.rng.randrange(9)
        if pick == 0:
            return "flag"
        if pick == 1:
            return f"style == {self.rng.choice(STYLES)!r}"
        if pick == 2:
            return f"style in ({self.rng.choice(STYLES)!r}, {self.rng.choice(STYLES)!r})"
        if pick == 3:
            return f"{self.iexpr()} in (1, 2, {self.iexpr()})"
        if pick == 4:
            return f"0 < {self.rng.choice(self.ints)} < {self.iexpr()}"
        if pick == 5 and d < 2:
            return f"({self.cond(d + 1)} {self.rng.choice(['and', 'or'])} {self.cond(d + 1)})"
        if pick == 6:
            return f"not {self.rng.choice(['flag', 'parts'])}"
        return f"{self.fexpr(d + 1)} {self.rng.choice(['<', '>', '<=', '>=', '==', '!='])} {self.fexpr(d + 1)}"

    def part(self, name: str | None = None) -> str:
        # a literal size <= 0 is refused at load by the interface contract (SD708): the fuzzer
        # compares runs, so such a literal becomes a frame size (computed sizes may still be <= 0)
        dims = [d if not _nonpositive_literal(d) else "CF.width" for d in (self.fexpr(1) for _ in range(3))]
        pos = [self.fexpr(2) for _ in range(3)]
        if name is not None or self.rng.random() < 0.3:
            label = name or self.rng.choice(['"slab"', 'f"leg_{len(parts)}"', 'f"bar_{style}"',
                                             'f"p_{w:.2f}"', 'f"p_{n}_{flag}"'])
            return f"make_part({label}, {', '.join(dims + pos)})"
        return f"Part({', '.join(dims + pos)})"

    # ------------------------------------------------------------ statements
    def emit(self, line: str, ind: int) -> None:
        self.lines.append("    " * ind + line)

    def stmt(self, ind: int, depth: int = 0) -> None:
        pick = self.rng.randrange(15 if depth < 2 else 8)
        if pick < 3:
            v = self.fresh("v")
            self.emit(f"{v} = {self.fexpr()}", ind)
            if ind == 1:
                self.floats.append(v)
        elif pick == 3:
            c = self.fresh("c")
            self.emit(f"{c} = {self.iexpr()}", ind)
            if ind == 1:
                self.ints.append(c)
        elif pick == 4:
            self.emit(f"parts.append({self.part()})", ind)
        elif pick == 5:
            a, b = self.fresh("a"), self.fresh("b")
            self.emit(f"{a}, {b} = {self.fexpr(1)}, {self.fexpr(1)}", ind)
            if ind == 1:
                self.floats += [a, b]
        elif pick == 6:
            self.emit(self._extend(), ind)
        elif pick == 7:
            s = self.fresh("s")
            self.emit(f"{s} = {self.rng.choice(['sum', 'max', 'min'])}({self.fexpr(2)} * i for i in range({self.iexpr()}))", ind)
            if ind == 1:
                self.floats.append(s)
        elif pick in (8, 9):
            self.emit(f"if {self.cond()}:", ind)
            self.block(ind + 1, depth + 1)
            r = self.rng.random()
            if r < 0.4:
                self.emit(f"elif {self.cond()}:", ind)
                self.block(ind + 1, depth + 1)
            if r < 0.7:
                self.emit("else:", ind)
                self.block(ind + 1, depth + 1)
        elif pick == 10:
            name = self.fresh("h")
            self.emit(f"if {self.cond()}:", ind)
            self.emit(f"{name} = {self.fexpr(1)}", ind + 1)
            if self.rng.random() < 0.5:
                self.emit("else:", ind)
                self.emit(f"{name} = {self.fexpr(1)}", ind + 1)
            if ind == 1:
                self.maybe.append(name)
        elif pick == 11:
            i = self.fresh("i")
            self.emit(f"for {i} in range({self.iexpr()}):", ind)
            self.floats.append(i)
            self.block(ind + 1, depth + 1)
            self.floats.remove(i)
            if ind == 1 and self.rng.random() < 0.3:
                self.maybe.append(i)        # read after a loop that may run zero times
        elif pick == 12:
            x = self.fresh("x")
            self.emit(f"for {x} in [{self.fexpr(2)}, {self.fexpr(2)}]:", ind)
            self.floats.append(x)
            self.emit(f"parts.append({self.part()})", ind + 1)
            self.floats.remove(x)
        elif pick == 13:
            d = self.fresh("d")
            self.emit(f"{d} = ({self.fexpr(2)}, {self.fexpr(2)}, {self.fexpr(2)})", ind)
            if ind == 1:
                self.floats.append(f"{d}[{self.rng.choice([0, 1, 2, -1])}]")
        else:
            label = self.rng.choice(['f"slat_{len(parts)}"', '"top"'])
            self.emit(f"parts.append({self.part(label)})", ind)

    def _extend(self) -> str:
        if self.rng.random() < 0.5:
            return f"parts += [{self.part()}]"
        return f"parts.extend([{self.part()}, {self.part()}])"

    def block(self, ind: int, depth: int) -> None:
        for _ in range(self.rng.randint(1, 3)):
            self.stmt(ind, depth)

    def program(self) -> str:
        self.emit("parts = []", 1)
        for _ in range(self.rng.randint(3, 8)):
            self.stmt(1)
        self.emit(f"parts.append({self.part()})", 1)
        self.emit("return parts", 1)
        body = "\n".join(self.lines)
        return ("from typing import List\nimport math\n\nTABLE = {\"a\": 0.3, \"b\": 0.5, \"c\": 2}\n"
                "SIZES = {\"a\": 1.0, \"b\": 0.25}\n\n\n"
                f"def f(CF: CoordFrame, {PARAMS}) -> List[Part]:\n{DOC}{body}\n")


def program(seed: int) -> str:
    return Gen(random.Random(seed)).program()


def paramsets(seed: int, k: int = 6) -> list[dict]:
    rng = random.Random(seed * 7919 + 1)
    out = [{"w": 0.5, "n": 2, "flag": False, "style": "a"}]
    for _ in range(k - 1):
        out.append({"w": rng.choice([rng.uniform(0.1, 0.9), 0.0, -0.5, 1e-9, 2.0, 1e300]),
                    "n": rng.choice([0, 1, 2, 3, 4, -1, 7]),
                    "flag": rng.random() < 0.5, "style": rng.choice(STYLES)})
    return out
