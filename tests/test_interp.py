"""The reference interpreter agrees with CPython.

Every test runs the same source twice: through shapedsl (``compile_library(...).call_raw``)
and through CPython (``exec`` in ``shapedsl.runtime.pyref.namespace()``), and compares the outcomes
exactly: the type and repr of every value (so ``2`` is not ``2.0`` and ``-0.0`` is not
``0.0``), or the CPython exception class name.
"""
from __future__ import annotations

import copy
import math
import random
import textwrap

import pytest

import shapedsl
from shapedsl import CoordFrame, ResourceLimitError, UserCodeError, compile_library
from shapedsl.runtime import pyref

# ------------------------------------------------------------------ harness


def canon(v):
    """A comparable form of a value that keeps int/float/bool apart and floats bit-exact."""
    t = type(v)
    if t in (int, bool, str) or v is None:
        return (t.__name__, repr(v))
    if t is float:
        return ("float", repr(v))
    if t is list:
        return ("list", tuple(canon(x) for x in v))
    if t is tuple:
        return ("tuple", tuple(canon(x) for x in v))
    if t is dict:
        return ("dict", tuple((canon(k), canon(x)) for k, x in v.items()))
    names = ("width", "height", "depth", "x_pos", "y_pos", "z_pos")
    if t.__name__ in ("Part", "CoordFrame"):
        return (t.__name__, tuple(canon(getattr(v, k)) for k in names), canon(getattr(v, "name", None)))
    raise AssertionError(f"unexpected value of type {t.__name__}: {v!r}")


def run_cpython(src: str, fn: str, args=(), kwargs=None, messages=False):
    ns = pyref.namespace()
    exec(compile(src, "t.py", "exec"), ns)
    try:
        return ("ok", canon(ns[fn](*copy.deepcopy(list(args)), **copy.deepcopy(kwargs or {}))))
    except Exception as exc:  # noqa: BLE001 - every CPython exception is an outcome
        return ("raise", type(exc).__name__) + ((str(exc),) if messages else ())


def run_shapedsl(src: str, fn: str, args=(), kwargs=None, messages=False):
    lib = compile_library(src, "t.py")
    try:
        return ("ok", canon(lib.call_raw(fn, *args, **(kwargs or {}))))
    except UserCodeError as exc:
        return ("raise", exc.error_type) + ((exc.user_message,) if messages else ())


def agree(src: str, fn: str = "f", *args, messages: bool = False, **kwargs):
    src = textwrap.dedent(src)
    expected = run_cpython(src, fn, args, kwargs, messages)
    got = run_shapedsl(src, fn, args, kwargs, messages)
    assert got == expected
    return got


def agree_expr(expr: str, messages: bool = False, **variables):
    """``expr`` evaluated with ``variables`` as parameters (so nothing is constant-folded)."""
    params = ", ".join(variables)
    src = f"import math\n\n\ndef f({params}):\n    return {expr}\n"
    return agree(src, "f", *variables.values(), messages=messages)


def agree_const(expr: str):
    """``expr`` as written (the lowering may fold it)."""
    return agree(f"import math\n\n\ndef f():\n    return {expr}\n")


def value(outcome):
    assert outcome[0] == "ok", outcome
    return outcome[1]


# ------------------------------------------------------------------ numbers
@pytest.mark.parametrize("expr", [
    "max(2, 2.0)", "max(2.0, 2)", "min(2, 2.0)", "min(0, 0.0)", "max(True, 1)", "max([1, 1.0, True])",
    "min([3, 1.0, 1])", "sum([1, 2.0])", "sum([1, 2])", "abs(-3)", "abs(-3.0)", "abs(True)",
    "7 / 2", "6 / 3", "2 ** 3", "2 ** -1", "2.0 ** 3", "4 ** 0.5", "int(3.9)", "int(-3.9)",
    "float(3)", "int('12')", "float('1e3')", "int(' 7 ')", "str(1.0)", "str(0.1 + 0.2)", "str(1e16)",
    "str(True)", "bool('')", "bool([0])", "math.floor(2.5)", "math.ceil(-2.5)", "math.trunc(-2.7)",
    "math.floor(-0.5)", "math.sqrt(4)", "math.pi * 2", "math.hypot(3, 4)", "math.fsum([0.1] * 10)",
])
def test_number_types_and_values(expr):
    agree_const(expr)


def test_max_of_int_and_float_is_the_int():
    out = agree_expr("max(a, b)", a=2, b=2.0)
    assert value(out) == ("int", "2")


@pytest.mark.parametrize("args,expected", [
    ((0.5,), ("int", "0")), ((1.5,), ("int", "2")), ((2.5,), ("int", "2")), ((-2.5,), ("int", "-2")),
    ((-0.5,), ("int", "0")), ((3.5,), ("int", "4")), ((2.675, 2), ("float", "2.67")),
    ((0.5, 0), ("float", "0.0")), ((-0.4, 0), ("float", "-0.0")), ((15, -1), ("int", "20")),
    ((25, -1), ("int", "20")), ((1.25, 1), ("float", "1.2")), ((7,), ("int", "7")),
])
def test_bankers_round(args, expected):
    names = ["a", "b"][: len(args)]
    out = agree_expr(f"round({', '.join(names)})", **dict(zip(names, args)))
    assert value(out) == expected
    agree_const(f"round({', '.join(repr(a) for a in args)})")


@pytest.mark.parametrize("a,b", [(-7, 2), (7, -2), (-7, -2), (7, 2), (-7.5, 2), (7.5, -2), (-7.5, -2.0),
                                 (-1e-20, 1.0), (-0.0, 5.0), (5, 0.5), (-6, 3), (-6.0, 3)])
def test_floordiv_and_mod_signs(a, b):
    agree_expr("(a // b, a % b)", a=a, b=b)
    agree_const(f"({a!r} // {b!r}, {a!r} % {b!r})")


@pytest.mark.parametrize("expr,variables", [
    ("-a", {"a": 0.0}), ("a * -1", {"a": 0.0}), ("abs(a)", {"a": -0.0}), ("a + b", {"a": -0.0, "b": 0.0}),
    ("a - b", {"a": -0.0, "b": 0.0}), ("math.copysign(1.0, a)", {"a": -0.0}), ("a == b", {"a": -0.0, "b": 0.0}),
    ("str(a)", {"a": -0.0}), ("f'{a:.1f}'", {"a": -0.0}), ("round(a)", {"a": -0.4}), ("max(a, b)", {"a": -0.0, "b": 0.0}),
    ("min(a, b)", {"a": 0.0, "b": -0.0}), ("math.sqrt(a)", {"a": -0.0}), ("math.atan2(b, a)", {"a": -0.0, "b": 0.0}),
    ("int(a)", {"a": -0.9}), ("-a", {"a": 0}), ("a * b", {"a": -1.0, "b": 0}), ("[a, b]", {"a": -0.0, "b": 0.0}),
])
def test_negative_zero(expr, variables):
    agree_expr(expr, **variables)


@pytest.mark.parametrize("expr", ["-0.0", "0.0 * -1", "-0.0 + 0.0", "-0.0 - 0.0", "-(0.0)", "(-0.0, 0.0)", "-0"])
def test_negative_zero_constants(expr):
    agree_const(expr)


@pytest.mark.parametrize("expr,error", [
    ("range(2.0)", "TypeError"), ("range(0, 5, 0)", "ValueError"), ("math.sqrt(-1)", "ValueError"),
    ("math.log(0)", "ValueError"), ("math.log(-1.0)", "ValueError"), ("math.acos(2)", "ValueError"),
    ("math.asin(-2.0)", "ValueError"), ("math.pow(-8, 1 / 3)", "ValueError"), ("math.fmod(1.0, 0.0)", "ValueError"),
    ("math.exp(1000)", "OverflowError"), ("math.pow(10.0, 400)", "OverflowError"), ("10.0 ** 400", "OverflowError"),
    ("1 / 0", "ZeroDivisionError"), ("1.0 / 0.0", "ZeroDivisionError"), ("1 // 0", "ZeroDivisionError"),
    ("1 % 0", "ZeroDivisionError"), ("1.0 // 0.0", "ZeroDivisionError"), ("5 % 0.0", "ZeroDivisionError"),
    ("0 ** -1", "ZeroDivisionError"), ("0.0 ** -1", "ZeroDivisionError"), ("int('x')", "ValueError"),
    ("'a' + 1", "TypeError"), ("[1] * 2.0", "TypeError"), ("None + 1", "TypeError"), ("'a' < 1", "TypeError"),
    ("min([])", "ValueError"), ("[1, 2][5]", "IndexError"), ("{'a': 1}['b']", "KeyError"),
    ("[1, 2].index(3)", "ValueError"), ("float('nan') > 1", None), ("int(float('inf'))", "OverflowError"),
    ("[1, 2, 3][::0]", "ValueError"),
])
def test_errors_have_cpython_classes(expr, error):
    src = f"import math\n\n\ndef f(z):\n    return {expr}\n"
    out = agree(src, "f", 0)
    if error is not None:
        assert out == ("raise", error)
    agree_const(expr)


def test_division_by_zero_messages():
    for expr in ("a / b", "a // b", "a % b"):
        agree_expr(expr, messages=True, a=1, b=0)
        agree_expr(expr, messages=True, a=1.0, b=0.0)


def test_float_evaluation_order():
    left = agree_expr("a + b + c", a=0.1, b=0.2, c=0.3)
    right = agree_expr("a + (b + c)", a=0.1, b=0.2, c=0.3)
    assert left != right  # (0.1 + 0.2) + 0.3 != 0.1 + (0.2 + 0.3)
    assert value(left) == ("float", "0.6000000000000001")
    assert value(right) == ("float", "0.6")
    big_left = agree_expr("a + b + b", a=1e16, b=1.0)
    big_right = agree_expr("a + (b + b)", a=1e16, b=1.0)
    assert big_left != big_right
    agree_expr("a * b * c", a=1e308, b=10.0, c=0.1)
    agree_expr("a * (b * c)", a=1e308, b=10.0, c=0.1)
    agree_const("0.1 + 0.2 + 0.3")
    agree_const("0.1 + (0.2 + 0.3)")
    agree_expr("sum([a, b, c])", a=0.1, b=0.2, c=0.3)


def test_bool_arithmetic():
    for expr in ("True + True", "True * 2.5", "-True", "True / 2", "sum([True, True, False])", "True == 1",
                 "True + 0.0", "[0, 1][True]", "True // 2", "False ** 0"):
        agree_const(expr)
    assert value(agree_const("True + True")) == ("int", "2")


@pytest.mark.parametrize("x", [1, 1.0, True, "a", None, [1], (1,), -0.0])
def test_isinstance_with_tuples(x):
    agree_expr("(isinstance(x, (int, float)), isinstance(x, bool), isinstance(x, int), "
               "isinstance(x, (list, tuple)), isinstance(x, str))", x=x)


# ------------------------------------------------------------------ lists, aliasing, unpacking
def test_list_aliasing():
    out = agree("""
        def f():
            a = [1, 2]
            b = a
            b.append(3)
            rows = [[0] * 2] * 2
            rows[0][0] = 1
            return a, b, rows
    """)
    assert value(out)[1][0] == ("list", (("int", "1"), ("int", "2"), ("int", "3")))


def test_helper_mutates_a_list_it_is_given():
    agree("""
        def push(xs: list, v: int) -> None:
            xs.append(v)


        def f():
            a = []
            push(a, 1)
            push(a, 2)
            return a
    """)


def test_augmented_add_on_lists_mutates_in_place():
    out = agree("""
        def f():
            a = [1]
            b = a
            b += [2]
            c = [1]
            d = c
            d = d + [2]
            e = [1]
            e += (3, 4)
            g = []
            g += "xy"
            m = [[1], [2]]
            m[0] += [9]
            t = (1,)
            u = t
            t += (2,)
            return a, b, c, d, e, g, m, t, u
    """)
    v = value(out)[1]
    assert v[0] == v[1] == ("list", (("int", "1"), ("int", "2")))
    assert v[2] == ("list", (("int", "1"),))


def test_list_plus_tuple_is_a_type_error():
    agree("""
        def f():
            a = [1]
            a = a + (2,)
            return a
    """)


@pytest.mark.parametrize("body", [
    "a, b = [1, 2, 3]", "a, b = [1]", "a, b = 5", "a, b = 'xyz'", "a, b = {'k': 1}",
    "(a, b), c = (1, 2), 3", "(a, b), c = (1, 2, 3), 4", "a, b = 'xy'",
    "for a, b in [(1, 2), (3,)]:\n        pass",
])
def test_tuple_unpacking(body):
    agree(f"def f():\n    a = b = c = 0\n    {body}\n    return a, b, c\n", messages=True)


def test_swap_and_chained_assignment():
    agree("""
        def f():
            a, b = 1, 2
            a, b = b, a
            x = y = [0]
            x.append(1)
            return a, b, x, y
    """)


def test_slices():
    agree("""
        def f():
            xs = [0, 1, 2, 3, 4, 5, 6, 7]
            s = "abcdefgh"
            return (xs[::-1], xs[5:1:-2], xs[-1:-4:-1], xs[10:], xs[:-10], xs[-3:], xs[1:7:3],
                    s[::-2], s[6:2:-1], s[-2], xs[:], (1, 2, 3)[::-1], xs[::-3], xs[7:0:-1])
    """)


def test_negative_indices_and_index_errors():
    agree("def f(xs: list):\n    return xs[-1], xs[-len(xs)]\n", "f", [1, 2, 3])
    agree("def f(xs: list):\n    return xs[-4]\n", "f", [1, 2, 3], messages=True)


# ------------------------------------------------------------------ scopes
def test_closures_read_enclosing_variables_at_call_time():
    out = agree("""
        def f():
            x = 1
            def g():
                return x * 10
            first = g()
            x = 2
            return first, g()
    """)
    assert value(out) == ("tuple", (("int", "10"), ("int", "20")))


def test_closure_sees_loop_variable_after_the_loop():
    agree("""
        def f():
            def last():
                return i
            out = []
            for i in range(3):
                out.append(last())
            return out, last()
    """)


def test_nested_closures_two_levels():
    agree("""
        def f(k: int):
            base = k
            def outer(a):
                def inner(b):
                    return base + a + b
                return inner(1)
            return outer(10)
    """, "f", 5)


def test_comprehension_variable_does_not_leak():
    out = agree("""
        def f():
            i = 10
            xs = [i * 2 for i in range(3)]
            ys = {i: i * i for i in range(2)}
            zs = sum(i for i in range(4))
            return i, xs, ys, zs
    """)
    assert value(out)[1][0] == ("int", "10")


def test_comprehensions_nested_and_filtered():
    agree("""
        def f(n: int):
            pairs = [(i, j) for i in range(n) for j in range(i) if (i + j) % 2 == 1]
            grid = [[i * j for j in range(3)] for i in range(n)]
            d = {k: v for k, v in zip("abc", range(3)) if v != 1}
            return pairs, grid, d
    """, "f", 4)


def test_comprehension_reads_enclosing_variables():
    agree("""
        def f():
            scale = 3
            xs = [scale * v for v in range(scale)]
            return xs
    """)


def test_generator_expressions_short_circuit():
    out = agree("""
        def f():
            seen = []
            def check(v):
                seen.append(v)
                return v > 2
            a = any(check(v) for v in range(10))
            n_any = len(seen)
            b = all(check(v) for v in range(10, 0, -1))
            n_all = len(seen)
            c = any([check(v) for v in range(5)])
            return a, n_any, b, n_all, c, len(seen)
    """)
    v = value(out)[1]
    assert v[1] == ("int", "4")


def test_sum_min_max_of_generators():
    agree("""
        def f(xs: list):
            return sum(x * 0.5 for x in xs), max(x % 3 for x in xs), sorted(x for x in xs), list(x for x in xs)
    """, "f", [5, 3, 8, 1])


def test_parenthesized_generator_with_a_keyword_argument():
    # `max((p.height for p in parts), default=0)` is valid Python (the generator is parenthesized)
    agree("""
        def f(xs: list):
            return min((x for x in xs), default=-1), max((x for x in xs if x > 100), default=0), sum((x for x in xs), 10)
    """, "f", [5, 3, 8, 1])


def test_chained_comparison_evaluates_middle_once():
    out = agree("""
        def f():
            calls = []
            def mid():
                calls.append(1)
                return 5
            def boom():
                calls.append(100)
                return 0
            a = 1 < mid() < 10
            b = 6 < mid() < boom()
            c = 1 < 2 < 3 > 2 == 2.0
            d = 1 < 3 < 2
            return a, b, c, d, calls
    """)
    assert value(out)[1][4] == ("list", (("int", "1"), ("int", "1")))


def test_boolean_operators_return_operands():
    agree("""
        def f():
            return (0 or "x", "" or [], 3 and 4, 0 and 1 / 0, None or 0.0, [] and 1, not 0, not [1])
    """)


def test_unbound_local_error():
    out = agree("""
        X = 1


        def f():
            y = X
            X = 2
            return y
    """, messages=True)
    assert out[:2] == ("raise", "UnboundLocalError")


def test_unbound_local_in_branch_not_taken():
    agree("""
        def f(flag: bool):
            if flag:
                v = 1
            return v
    """, "f", False, messages=True)


def test_free_variable_name_error():
    out = agree("""
        def f():
            def g():
                return z
            r = g()
            z = 1
            return r
    """)
    assert out == ("raise", "NameError")


def test_module_constants_and_late_bound_globals():
    agree("""
        SCALE = 2.0
        NAMES = ["a", "b"]


        def helper(v):
            return v * SCALE + OFFSET


        OFFSET = 0.5


        def f():
            return helper(3), NAMES[-1]
    """)


def test_mutable_default_is_shared_between_calls_within_a_run():
    agree("""
        def acc(v, seen=[]):
            seen.append(v)
            return len(seen)


        def f():
            acc(1)
            acc(2)
            return acc(3)
    """)


def test_default_arguments_are_evaluated_at_definition():
    agree("""
        K = 2


        def g(v, k=K):
            return v * k


        K = 5


        def f():
            return g(3), K
    """)


# ------------------------------------------------------------------ strings
@pytest.mark.parametrize("x,i,s", [(3.14159, 7, "leg"), (-0.0005, -3, "it's"), (1234.5, 123, 'a"b')])
def test_fstrings_with_format_specs(x, i, s):
    agree_expr("f'{x:.3f}|{i:02d}|{x:+.2e}|{s!r}|{x!s:>12}|{i:>5}|{x:%}|{i:,}|{x:g}|{s:^9}|{i:+d}|{x}|{{}}'",
               x=x, i=i, s=s)


def test_fstring_conversions_and_nesting():
    agree("""
        def f(xs: list, d: dict):
            return f"{xs!r} {d} {xs[0]:.1f} {len(xs):03} {'yes' if xs else 'no'} {d['k']!r}"
    """, "f", [1.25, 2], {"k": "v"})


def test_fstring_format_errors():
    agree_expr("f'{s:d}'", s="abc")
    agree_expr("f'{x:d}'", x=1.5)


def test_string_methods():
    agree("""
        def f(s: str):
            return (s.lower(), s.upper(), s.strip(), s.lstrip(), s.rstrip(), s.strip(" x"),
                    s.startswith("  A"), s.endswith("z "), s.replace("b", "BB"), s.replace("b", "", 1),
                    s.split(), s.split("b"), s.split(" ", 2), "-".join(s.split()), ", ".join(["a", "b"]),
                    "".join([]), s.strip().split("_"), "a,b,,c".split(","), s.count("b"), s.find("q"))
    """, "f", "  Abc_bX yz ")


def test_string_method_errors():
    agree("def f():\n    return '-'.join([1, 2])\n")
    agree("def f():\n    return 'abc'.index('z')\n")


def test_string_concatenation_and_repetition():
    agree_expr("(a + b, a * 3, 2 * b, a * 0, a * -1, a < b, a in b, 'b' in a)", a="ab", b="abc")


# ------------------------------------------------------------------ containers and iteration
def test_dict_iteration_order():
    agree("""
        def f():
            d = {}
            d["z"] = 1
            d["a"] = 2
            d["m"] = 3
            d["z"] = 4
            v = d.pop("a")
            d["a"] = v
            out = []
            for k in d:
                out.append(k)
            return out, list(d.keys()), list(d.values()), list(d.items()), d.get("q"), d.get("q", 0), d
    """)


def test_dict_comprehension_and_dict_builtin():
    agree("""
        def f():
            d = dict([("b", 1), ("a", 2)])
            e = {k: d[k] * 2 for k in sorted(d)}
            return d, e, len(d), "a" in d, 2 in d
    """)


def test_sorted_reverse_is_stable():
    # equal values of different types show the stability: reverse keeps their order
    out = agree("""
        def f():
            xs = [1, 2.0, 1.0, True, 2, 0]
            return sorted(xs), sorted(xs, reverse=True), sorted("hello", reverse=True), list(reversed(xs))
    """)
    assert value(out)[1][1] == ("list", (("float", "2.0"), ("int", "2"), ("int", "1"), ("float", "1.0"),
                                          ("bool", "True"), ("int", "0")))


def test_key_functions():
    out = agree("""
        def first(p):
            return p[0]


        def neg(v):
            return -v


        def f():
            pairs = [(1, "a"), (2, "b"), (1, "c"), (2, "d"), (0, "e")]
            ys = [3, 1, 2]
            ys.sort(key=neg)
            return (sorted(pairs, key=first, reverse=True), sorted(pairs, key=first),
                    max(pairs, key=first), min([3, 1.0, 2], key=neg), ys)
    """)
    first = value(out)[1][0][1]
    assert [x[1][1] for x in first] == [("str", "'b'"), ("str", "'d'"), ("str", "'a'"), ("str", "'c'"), ("str", "'e'")]


def test_key_function_that_raises():
    agree("""
        def bad(v):
            return 1 / v


        def f():
            return sorted([1, 0], key=bad)
    """)


def test_list_sort_in_place():
    agree("""
        def f():
            xs = [3, 1, 2]
            ys = xs
            r = xs.sort(reverse=True)
            return r, xs, ys
    """)


def test_enumerate_and_zip():
    agree("""
        def f():
            a = [(i, v) for i, v in enumerate("abc", start=1)]
            b = list(enumerate([5, 6], 10))
            c = list(zip([1, 2, 3], "ab"))
            d = [x + y for x, y in zip([1, 2], [10, 20, 30])]
            e = list(zip())
            return a, b, c, d, e
    """)


def test_list_methods():
    agree("""
        def f():
            xs = [1, 2, 3]
            xs.insert(0, 9)
            xs.insert(100, 7)
            xs.extend(range(2))
            p = xs.pop()
            q = xs.pop(0)
            return xs, p, q, xs.index(3), xs.count(1), [].count(0)
    """)


def test_list_pop_empty():
    agree("def f():\n    return [].pop()\n", messages=True)


def test_loops_with_else_break_continue():
    agree("""
        def f(n: int):
            out = []
            for i in range(n):
                if i % 2:
                    continue
                if i > 6:
                    break
                out.append(i)
            else:
                out.append(-1)
            k = 0
            while k < 3:
                k += 1
            else:
                out.append(k)
            return out
    """, "f", 5)
    agree("def f(n: int):\n    for i in range(n):\n        if i > 2:\n            break\n    else:\n        return -1\n    return i\n",
          "f", 10)


def test_early_and_multiple_returns():
    src = """
        def f(x):
            if x < 0:
                return "neg"
            elif x == 0:
                return
            for i in range(10):
                if i * i > x:
                    return i
            return x, "big"
    """
    for x in (-1, 0, 5, 1000):
        agree(src, "f", x)


def test_assert_and_raise():
    agree("def f(x):\n    assert x > 0, f'x must be positive, got {x}'\n    return x\n", "f", -1, messages=True)
    agree("def f(x):\n    assert x\n    return x\n", "f", 0, messages=True)
    agree("def f(x):\n    if x > 1:\n        raise ValueError('too big: ' + str(x))\n    return x\n", "f", 2, messages=True)
    agree("def f(x):\n    raise NotImplementedError\n", "f", 1, messages=True)
    agree("def f(x):\n    raise KeyError('k')\n", "f", 1, messages=True)


def test_helper_calls_with_keywords_and_defaults():
    agree("""
        def box(w, h=2.0, d=None):
            return w, h, d
    """, "box", 1, d=3)
    agree("""
        def g(a, b=2):
            return a - b


        def f():
            return g(5), g(5, 1), g(b=1, a=5), g(5, b=0.5)
    """)


def test_call_argument_errors_at_run_time():
    src = "def g(a, b=2):\n    return a - b\n"
    for call in [((1, 2, 3), {}), ((), {}), ((1,), {"a": 2}), ((1,), {"c": 2})]:
        assert run_shapedsl(src, "g", *call)[:2] == run_cpython(src, "g", *call)[:2]


# ------------------------------------------------------------------ default ops
def test_parts_and_frames_agree():
    agree("""
        from typing import List


        def f(w: float):
            cf = CoordFrame(w, 2, 3.0, 0, -0.5, 0.25)
            p = Part(1, 2.0, 3, 0.0, 0, -1, name="p")
            q = make_part("leg", 0.1, 0.2, 0.3, 1, 2, 3)
            g = group_parts([p, q], [0, 1])
            return cf, p, q, g, p.dimensions, q.position, cf.width, q.name, Part(1, 1, 1, 0, 0, 0).name
    """, "f", 0.5)


def test_group_parts_errors():
    agree("def f():\n    return group_parts([], [])\n", messages=True)
    agree("def f():\n    return group_parts([Part(1, 1, 1, 0, 0, 0)], [3])\n")


# ------------------------------------------------------------------ random
SAMPLER = """
from typing import List
import random


def legs(CF: CoordFrame, n: int = 4, w: float = 0.1) -> List[Part]:
    out = []
    for i in range(n):
        x = CF.x_pos - CF.width / 2 + (i + 0.5) * CF.width / n
        out.append(make_part(f"leg_{i}", w * CF.width, CF.height, w * CF.depth, x, CF.y_pos, CF.z_pos))
    return out


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    n = random.randint(2, 6)
    w = random.uniform(0.05, 0.2)
    style = random.choice(["a", "b", "c"])
    order = [1, 2, 3, 4]
    random.shuffle(order)
    picks = random.sample(range(10), 3)
    g = random.gauss(0.0, 1.0)
    r = random.random()
    h = G_CF.height * (0.5 + 0.4 * r)
    cf = CoordFrame(G_CF.width, h, G_CF.depth, G_CF.x_pos, G_CF.y_pos - (G_CF.height - h) / 2, G_CF.z_pos)
    parts = legs(cf, n, w)
    parts.append(make_part(f"{style}{order}{picks}{g:.6f}", G_CF.width, G_CF.height - h, G_CF.depth,
                           G_CF.x_pos, G_CF.y_pos + h / 2, G_CF.z_pos))
    return parts
"""
FRAME = (1.0, 0.8, 0.6, 0.0, 0.0, 0.0)


def _cpython_sample(seed):
    state = random.getstate()
    try:
        ns = pyref.namespace()
        exec(compile(SAMPLER, "sampler.py", "exec"), ns)
        random.seed(seed)
        return [canon(p) for p in ns["sample_shape"](ns["CoordFrame"](*FRAME))]
    finally:
        random.setstate(state)


@pytest.mark.parametrize("seed", [0, 3, 12345])
def test_random_matches_cpython_after_seed(seed):
    lib = compile_library(SAMPLER, "sampler.py")
    parts = lib.call("sample_shape", CoordFrame(*FRAME), seed=seed)
    assert [canon(p) for p in parts] == _cpython_sample(seed)


def test_seed_3_explicitly():
    lib = compile_library(SAMPLER, "sampler.py")
    a = lib.call("sample_shape", CoordFrame(*FRAME), seed=3)
    b = lib.call("sample_shape", CoordFrame(*FRAME), seed=3)
    c = lib.call("sample_shape", CoordFrame(*FRAME), seed=4)
    assert [p.as_tuple() for p in a] == [p.as_tuple() for p in b]
    assert [(p.as_tuple(), p.name) for p in a] != [(p.as_tuple(), p.name) for p in c]
    assert [canon(p) for p in a] == _cpython_sample(3)


def test_host_random_state_untouched():
    lib = compile_library(SAMPLER, "sampler.py")
    random.seed(99)
    state = random.getstate()
    lib.call("sample_shape", CoordFrame(*FRAME), seed=3)
    lib.call_raw("sample_shape", CoordFrame(*FRAME), seed=7)
    assert random.getstate() == state
    expected_next = random.random()
    random.setstate(state)
    lib.call("sample_shape", CoordFrame(*FRAME), seed=5)
    assert random.random() == expected_next


# ------------------------------------------------------------------ the documented divergence and limits
@pytest.mark.parametrize("base,exp", [(-8.0, 1 / 3), (-8, 0.5), (-0.5, 2.5), (-1.0, -0.5)])
def test_negative_base_fractional_power_is_value_error(base, exp):
    src = "def f(a, b):\n    return a ** b\n"
    cp = pyref.namespace()
    exec(compile(src, "t.py", "exec"), cp)
    assert isinstance(cp["f"](base, exp), complex)  # CPython: complex; shapedsl has no complex
    lib = compile_library(src, "t.py")
    with pytest.raises(UserCodeError) as info:
        lib.call_raw("f", base, exp)
    assert info.value.error_type == "ValueError"
    assert info.value.line == 2


def test_negative_base_integral_power_agrees():
    agree_expr("(a ** 2.0, a ** 3, a ** -1, a ** 0.0)", a=-8.0)


def test_constant_negative_fractional_power_raises_at_run_time():
    lib = compile_library("def f():\n    return (-8.0) ** 0.5\n", "t.py")
    with pytest.raises(UserCodeError) as info:
        lib.call_raw("f")
    assert info.value.error_type == "ValueError"


@pytest.mark.parametrize("src,args", [
    ("def f():\n    return 2 ** 64\n", ()),
    ("def f(a, b):\n    return a ** b\n", (2, 64)),
    ("def f(a, b):\n    return a ** b\n", (2, 63)),
    ("def f(a):\n    return a * a\n", (2 ** 40,)),
    ("def f(a):\n    return a + a\n", (2 ** 62,)),
    ("def f(a):\n    return -a - a\n", (2 ** 62 + 1,)),
    ("def f(a):\n    return int(a)\n", (1e19,)),
    ("def f(a):\n    return round(a)\n", (1e300,)),
    ("def f(a):\n    return math.floor(a)\n", (1e300,)),
    ("def f(a):\n    return sum([a, a, a])\n", (2 ** 62,)),
    ("def f(a):\n    x = a\n    x *= 4\n    return x\n", (2 ** 62,)),
])
def test_int64_overflow_is_a_resource_limit(src, args):
    lib = compile_library("import math\n\n\n" + src, "t.py")
    with pytest.raises(ResourceLimitError) as info:
        lib.call_raw("f", *args)
    assert info.value.resource == "int_bits"
    assert isinstance(info.value, shapedsl.ShapeDSLError)


def test_int64_bounds_themselves():
    lib = compile_library("def f(a):\n    return a - 1, -a\n", "t.py")
    assert lib.call_raw("f", 2 ** 62) == (2 ** 62 - 1, -(2 ** 62))
    lib = compile_library("def f():\n    return 2 ** 62 + (2 ** 62 - 1), -(2 ** 62) - 2 ** 62\n", "t.py")
    assert lib.call_raw("f") == (2 ** 63 - 1, -(2 ** 63))


def test_step_limit_stops_an_endless_loop():
    lib = compile_library("def f():\n    n = 0\n    while True:\n        n += 1\n    return n\n", "t.py")
    with pytest.raises(ResourceLimitError) as info:
        lib.call_raw("f", limits=shapedsl.Limits(steps=10_000))
    assert info.value.resource in ("steps", "timeout_s")


def test_print_is_accepted_and_ignored(capsys):
    out = agree("def f(x):\n    print('debug', x)\n    return x * 2\n", "f", 4)
    assert value(out) == ("int", "8")
    captured = capsys.readouterr()
    # CPython printed; shapedsl must not have (only one line in total)
    assert captured.out.count("debug") == 1


def test_user_code_error_line_and_type():
    lib = compile_library("def f(xs: list):\n    a = 1\n    return xs[a + 5]\n", "t.py")
    with pytest.raises(UserCodeError) as info:
        lib.call_raw("f", [1])
    assert info.value.error_type == "IndexError"
    assert info.value.line == 3


# ------------------------------------------------------------------ broad agreement tables
@pytest.mark.parametrize("expr", [
    "-2 ** 2", "2 ** 3 ** 2", "2 ** -2 ** 2", "-x ** 0.5", "not 1 == 2", "1 if 0 else 2 if 1 else 3",
    "1 < 2 == 2.0", "'%d-%s' % (3, 'a')", "'%5.2f' % 3.14159", "str([0.1, -0.0, 1e16, 2])",
    "f'{x:08.3f}|{x:_}|{i:x}|{i:b}|{s:10}|{i:o}|{x:.0f}|{x:e}|{x!r:>10}|{s!r:^12}|{i:+05d}|{x:.2%}|{i:#x}|{x:,.2f}'",
    "round(2.5, None)", "int(True) + float(True)", "int('10', base=2)", "int('ff', 16)", "math.log(8, 2)",
    "math.pow(2, 3)", "math.isclose(1.0, 1.001, rel_tol=1e-2)", "math.nan != math.nan", "[math.nan] == [math.nan]",
    "math.floor(float('inf'))", "math.floor(float('nan'))", "sorted([1, 'a'])", "(1, 2) + [3]", "{(1, 2): 3}[1, 2]",
    "{[1]: 2}", "'abc'[5]", "dict(a=1, b=2)", "list(zip([1, 2], [3], strict=True))", "enumerate([1], start=1.5)",
    "str(Part(1, 2, 3, 0, 0, 0, name='p'))", "f'{CoordFrame(1, 2.0, 3, 0, 0, 0)}'",
    "Part(1, 1, 1, 0, 0, 0) == Part(1, 1, 1, 0, 0, 0)", "CoordFrame(1, 1, 1, 0, 0, 0).name", "len(Part(1, 1, 1, 0, 0, 0))",
    "' a b '.split(None, 1)", "'a b c'.split(maxsplit=1)", "'abc'.replace('', '-')", "','.join('abc')", "max([])",
    "max([], default=None)", "max('a', 'b')", "sum([[1], [2]], [])", "sum([0.1] * 3)", "sum(range(5), 10)",
    "sum([], 0.0)", "sum([1e16, 1.0, -1e16])", "any([])", "all([])", "list(range(10, 0, -3))", "len(range(0, 10, 3))",
    "range(5)[-1]", "3 in range(5)", "2.0 in [1, 2]", "'ab' in 'cabd'", "[1, 2] < [1, 3]", "(1, 'a') < (1, 'b')",
    "'B' < 'a'", "1 == 1.0 == True", "0.1 + 0.2 == 0.3", "10 ** 18 // 7", "-(10 ** 18) // 7", "7 % -3.5",
    "int(-0.0)", "float('-0')", "str(round(-0.45, 1))", "round(1e15 + 0.5)", "round(1234.5678, -2)",
    "round(0.125, 2)", "round(0.375, 2)", "(-2) ** 3", "(-2) ** -2", "(-2.0) ** -2", "-0.0 % -1.0", "0.0 % -1.0",
    "-0.0 // 1.0", "math.inf % 2", "float('1e500')", "isinstance(1, 2)", "isinstance(1, (str, (float, int)))",
    "int('1.5')", "(1, 2.0) == (1.0, 2)", "[(a, b) for a, b in zip('ab', 'cd')]", "' '.join(str(v) for v in [1, 2.5, True])",
    "{k: v for k, v in [(1, 2), (1, 3)]}", "[i for i in range(3) if i if i > 1]",
])
def test_expression_table(expr):
    agree_expr(expr, messages=True, x=4.0, i=42, s="ab'c")


STATEMENTS = {
    "augmented global is unbound local": "X = 1\n\ndef f():\n    X += 1\n    return X\n",
    "generator reads variables late": "def f():\n    k = 1\n    g = (i * k for i in range(3))\n    k = 10\n    return sum(g)\n",
    "generator first iterable is eager": "def f():\n    xs = [1, 2]\n    g = (i for i in xs)\n    xs = [9]\n    return list(g)\n",
    "generator sees appended items": "def f():\n    xs = [1, 2]\n    g = (i for i in xs)\n    xs.append(3)\n    return list(g)\n",
    "generator is exhausted once": "def f():\n    g = (i for i in range(3))\n    return list(g), list(g)\n",
    "dict changed during iteration": "def f():\n    d = {1: 2}\n    for k in d:\n        d[k + 1] = 0\n    return d\n",
    "list mutated during iteration": "def f():\n    xs = [1, 2, 3]\n    out = []\n    for x in xs:\n        if x == 1:\n            xs.remove(x)\n        out.append(x)\n    return out, xs\n",
    "functions as values": "def g(v):\n    return v * 2\n\ndef f():\n    fns = [g, abs, max]\n    h = g\n    return h(2), fns[1](-3), fns[2](1, 5)\n",
    "locals shadow builtins": "def f():\n    max = 3\n    len = [1]\n    return max, len\n",
    "globals shadow builtins": "round = 2\n\ndef f():\n    return round\n",
    "subscript assignment order": "def f():\n    log = []\n    def i():\n        log.append('i')\n        return 0\n    def v():\n        log.append('v')\n        return 5\n    def c():\n        log.append('c')\n        return xs\n    xs = [0]\n    c()[i()] = v()\n    c()[i()] += v()\n    return log, xs\n",
    "argument and literal order": "def f():\n    log = []\n    def t(x):\n        log.append(x)\n        return x\n    def g(a, b, c=0, d=0):\n        return a\n    g(t(1), t(2), d=t(3), c=t(4))\n    r = {t('k1'): t('v1'), t('k2'): t('v2')}\n    s = t(5) + t(6) * t(7)\n    return log\n",
    "tuple targets assign left to right": "def f():\n    xs = [0, 0, 0]\n    i, xs[i] = 1, 2\n    return xs\n",
    "chained assignment left to right": "def f():\n    xs = [0, 0]\n    i = xs[i] = 1\n    return xs\n",
    "nested def used before definition": "def f():\n    r = g()\n    def g():\n        return 1\n    return r\n",
    "str item assignment": "def f():\n    s = 'abc'\n    s[0] = 'x'\n    return s\n",
    "tuple item assignment": "def f():\n    s = (1, 2)\n    s[0] = 3\n    return s\n",
    "augmented missing key": "def f():\n    d = {}\n    d['a'] += 1\n    return d\n",
    "slice assignment": "def f():\n    xs = [1, 2, 3]\n    xs[0:2] = [7]\n    return xs\n",
    "for target subscript": "def f():\n    xs = [0, 0]\n    for xs[0] in range(3):\n        pass\n    return xs\n",
    "nested unpack in for": "def f():\n    out = []\n    for i, (a, b) in enumerate([(1, 2), (3, 4)]):\n        out.append(i * a + b)\n    return out\n",
    "while else with break": "def f():\n    i = 0\n    while i < 5:\n        i += 1\n        if i == 3:\n            break\n    else:\n        i = -1\n    return i\n",
    "closures in a loop bind late": "def f():\n    fs = []\n    for i in range(3):\n        def g():\n            return i\n        fs.append(g)\n    return [h() for h in fs]\n",
    "closures with default bind early": "def f():\n    fs = []\n    for i in range(3):\n        def g(i=i):\n            return i\n        fs.append(g)\n    return [h() for h in fs]\n",
    "inner augmented assignment": "def f():\n    x = 1\n    def g():\n        x += 1\n        return x\n    return g()\n",
    "inner assignment makes a local": "def f():\n    x = 1\n    def g():\n        y = x\n        x = 2\n        return y\n    return g()\n",
    "comprehension reads a later variable": "def f():\n    g = [x * y for x in range(2)]\n    y = 1\n    return g\n",
    "annotated without value stays unbound": "def f():\n    y: float\n    return y\n",
    "dict views are live": "def f():\n    d = {'a': 1}\n    k = d.keys()\n    d['b'] = 2\n    return list(k), len(d.items())\n",
    "string accumulation": "def f():\n    s = ''\n    for i in range(3):\n        s += str(i)\n    return s\n",
    "semicolons and one-line if": "def f(x=1):\n    a = 1; b = 2\n    if x: return a + b\n    return 0\n",
    "nfkc identifiers": "def f():\n    \ufb01 = 1\n    return fi\n",
    "error inside a helper": "def g():\n    return [][0]\n\ndef f():\n    return g()\n",
    "list repetition aliases": "def f():\n    xs = [[]] * 3\n    xs[0].append(1)\n    return xs\n",
    "string escapes": "def f():\n    return '\\t\\n\\x41\\u00e9\\N{BULLET}', r'\\n', 'a' 'b', '''x\ny'''\n",
    "fstring braces and concatenation": "def f(x=1):\n    return f'{{{x}}}', f'{x}' f'{x + 1}', F'{x}', f'''a\n{x}\nb'''\n",
}


@pytest.mark.parametrize("name", list(STATEMENTS))
def test_statement_table(name):
    agree("import math\n\n" + STATEMENTS[name], "f", messages=True)


@pytest.mark.parametrize("expr", ["rf'\\{x}'", "f'\\N{BULLET}{x}'", "rf'\\d{x}'", "f'\\N{DEGREE SIGN}={x}'"])
def test_fstring_escapes_next_to_fields(expr):
    # valid CPython: a raw backslash before a field, and a named escape (its braces are no field)
    agree_expr(expr, messages=True, x=1)
