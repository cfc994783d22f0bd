"""Named regressions of the grid backends (issue 15): each case runs under CPython, the reference
interpreter and every registered backend, which must agree bit for bit; ``fast`` says whether
the numba backend must run the case itself (exactly) or must decline it."""
import textwrap

import pytest

from threeway import compare, library

PART = "Part({}, 1.0, 1.0, 0.0, 0.0, 0.0)"


def _case(body, params, sets, fast=True, prelude=""):
    rep = compare(library(body, params, prelude), "f", sets)
    assert not rep.mismatches, rep.mismatches
    if fast:
        assert "numba" not in rep.declined, rep.declined
        assert rep.fast["numba"] > 0
    else:
        assert "numba" in rep.declined
    return rep


# ---------------------------------------------------------------- the process never dies
def test_name_bound_on_one_branch_raises_unbound_local():
    # the jitted executor read an unset typed list and segfaulted
    _case(f"if flag:\n    xs = [{PART.format(1.0)}]\nxs.append({PART.format(2.0)})\nreturn xs",
          "flag: bool = False", [{"flag": False}, {"flag": True}])


def test_loop_variable_after_zero_trip_loop_raises_unbound_local():
    _case(f"for i in range(n):\n    pass\nreturn [{PART.format('i + 1.0')}]", "n: int = 0",
          [{"n": 0}, {"n": 2}])


def test_if_elif_chain_without_else_over_an_option():
    _case(f"if s == 'a':\n    h = 1.0\nelif s == 'b':\n    h = 2\nreturn [{PART.format('h')}]",
          "s: str = 'a'", [{"s": "a"}, {"s": "b"}, {"s": "c"}])


def test_while_true_with_break_binds_after_loop():
    _case(f"k = 0\nwhile True:\n    k += 1\n    last = k * 0.5\n    if k >= n:\n        break\n"
          f"return [{PART.format('last')}]", "n: int = 2", [{"n": 1}, {"n": 3}])


def test_for_else_skipped_by_break_leaves_name_unbound():
    _case(f"for i in range(3):\n    if i == n:\n        break\nelse:\n    y = 1.0\nreturn [{PART.format('y')}]",
          "n: int = 1", [{"n": 1}, {"n": 5}], fast=False)


def test_nested_helper_reading_a_maybe_unbound_name_is_declined():
    _case(f"if flag:\n    w = 2.0\ndef g():\n    return w\nreturn [{PART.format('g()')}]",
          "flag: bool = False", [{"flag": False}, {"flag": True}], fast=False)


# ---------------------------------------------------------------- silent wrong results
def test_int_multiplication_overflow_fails():
    _case(f"m = n * 4\nreturn [{PART.format('1.0 + m * 0.0')}]", "n: int = 1", [{"n": 2 ** 62}, {"n": 2}])


def test_int_power_overflow_fails():
    _case(f"m = 3 ** n\nreturn [{PART.format('1.0 + m % 10')}]", "n: int = 1", [{"n": 40}, {"n": 39}])


def test_int_power_is_exact():
    # 3 ** 35 needs 56 bits: through float64 its last digit was 5, CPython's is 8
    _case(f"return [{PART.format('1.0 + 3 ** n % 10')}]", "n: int = 35", [{"n": 35}, {"n": 3}, {"n": -1}])


def test_int_sum_overflow_fails():
    _case(f"xs = [n, n, n]\nreturn [{PART.format('1.0 + sum(xs) * 0.0')}]", "n: int = 1",
          [{"n": 2 ** 62}, {"n": 5}])


def test_floor_of_huge_float_fails():
    _case(f"m = math.floor(a * 1e300)\nreturn [{PART.format('1.0 + m * 0.0')}]", "a: float = 1.0",
          [{"a": 1.0}, {"a": 1e-300}, {"a": -1.0}])


def test_sign_of_zero_of_ints_carried_as_floats():
    # b holds an int or a float; -b of int 0 is 0, of float 0.0 is -0.0
    _case("b = 0 if k > 0 else 0.0\nc = -b\nreturn [Part(math.copysign(3.0, c), 1.0, 1.0, 0.0, 0.0, 0.0)]",
          "k: int = 1", [{"k": 1}, {"k": 0}])


def test_fstring_compared_is_not_a_constant():
    _case(f"s = f'{{k}}'\nif s == '1':\n    return [{PART.format(1.0)}]\nreturn [{PART.format(2.0)}]",
          "k: int = 1", [{"k": 1}, {"k": 2}], fast=False)


def test_fstring_as_part_name_runs():
    _case("return [make_part(f'leg_{k}', 1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]", "k: int = 1", [{"k": 1}])


def test_membership_builds_the_whole_tuple_first():
    _case(f"if b in (1, 2, 10 // b):\n    return [{PART.format(1.0)}]\nreturn [{PART.format(2.0)}]",
          "b: int = 0", [{"b": 0}, {"b": 1}, {"b": 5}])


def test_chained_comparison_is_lazy():
    _case(f"if 0 < b < sum(10 // v for v in range(b, 3)):\n    return [{PART.format(1.0)}]\n"
          f"return [{PART.format(2.0)}]", "b: int = 0", [{"b": 0}, {"b": 1}], fast=False)
    _case(f"if 0 < b < 10 // b:\n    return [{PART.format(1.0)}]\nreturn [{PART.format(2.0)}]",
          "b: int = 0", [{"b": 0}, {"b": 1}, {"b": 2}])


def test_negative_base_to_huge_integral_power():
    _case(f"x = (-2.5) ** (-1e300 * b)\nreturn [{PART.format('1.0 + x')}]", "b: float = 1.0",
          [{"b": 1.0}, {"b": 0.5}])


def test_negated_empty_float_sum_is_int_zero():
    _case("x = -sum(v * 1.0 for v in range(b))\n"
          "return [Part(math.copysign(1.0, x), 1.0, 1.0, 0.0, 0.0, 0.0)]", "b: int = 0", [{"b": 0}, {"b": 2}])


def test_float_index_raises_type_error():
    _case(f"xs = [1.0, 2.0]\nreturn [{PART.format('xs[b / 2]')}]", "b: int = 0", [{"b": 0}, {"b": 2}])


def test_step_limit_counts_membership_and_range_step_once():
    from shapedsl import Limits
    import numpy as np
    from shapedsl.backends.grid import run_grid
    from shapedsl.backends.per_call import run_reference
    import shapedsl
    src = library(f"out = []\nfor i in range(0, n, max(1, k)):\n    if i in (1, 2, 3, 4, 5):\n"
                  f"        out.append({PART.format(1.0)})\nreturn out", "n: int = 10, k: int = 1")
    lib = shapedsl.compile_library(src, "<steps>")
    sets = [{"n": n, "k": 1} for n in range(6, 12)]
    frames = np.zeros((1, 6)) + 1.0
    # the limits around the exact step count of these runs: pass on one side, fail on the other
    for steps in range(60, 120, 3):
        lim = Limits(steps=steps)
        ref = run_reference(lib, "f", frames, sets, lim)
        fast = run_grid(lib, "f", frames, sets, lim, backend="numba")
        assert fast.fast_executions == len(sets)
        assert np.array_equal(ref.ok, fast.result.ok), steps


def test_list_concatenation_past_the_list_limit_fails():
    _case(f"xs = [{PART.format(1.0)}]\nfor i in range(n):\n    xs = xs + xs\nreturn [xs[0]]",
          "n: int = 3", [{"n": 3}, {"n": 21}])


# ---------------------------------------------------------------- coverage (run jitted, exactly)
def test_llm_style_constructs_run_jitted_exactly():
    # round to digits, dict.get, math.hypot / log(x, base), f-string fields that may raise,
    # extend and truth of number lists, iteration over a literal list of tuples
    body = """
    xs = []
    if not xs:
        xs.extend([w * 2.0, w + 1.0])
    size = SIZES.get(style, 0.5) * round(w * CF.width, 2)
    r = math.hypot(w, CF.depth) + math.log(CF.height + w, 2.0 + n)
    parts = []
    for k, (dx, dz) in enumerate([(0.1, 0.2), (-0.1, w)]):
        parts.append(make_part(f"leg_{k}_{10 // n}", size + xs[k] * 0.0, r, 0.1 + round(n, 1), dx, 0.0, dz))
    return parts
"""
    _case(textwrap.dedent(body), 'w: float = 0.5, n: int = 2, style: str = "a"',
          [{"w": 0.5, "n": 2, "style": "a"}, {"w": 0.125, "n": 0, "style": "b"}, {"w": 0.305, "n": 1, "style": "c"},
           {"w": -2.5, "n": -3, "style": "a"}, {"w": 0.3, "n": -1, "style": "b"}],
          prelude='SIZES = {"a": 1.0, "b": 0.25}\n')


def test_list_slices_clamp_like_cpython():
    body = f"""xs = [w, w * 2.0, w + 1.0, 3.0]
ps = [{PART.format('1.0')}, {PART.format('2.0')}]
ys = xs[a:b] + xs[:a] + xs[b:] + xs[:]
out = ps[a:] + ps[:b]
for y in ys[1:-1]:
    out.append({PART.format('y')})
return out"""
    _case(body, "w: float = 0.5, a: int = 1, b: int = 2",
          [{"w": 0.5, "a": a, "b": b} for a in (-5, -1, 0, 1, 3, 9) for b in (-9, -2, 0, 2, 4, 7)])


# ---------------------------------------------------------------- issue 11: every example proposal
def test_dict_display_looked_up_at_once():
    # storage plinth/1: {"front": [a], "back": [b], ...}[panels]; a repeated key keeps its last
    # value, a missing key raises KeyError, every value is built first
    _case(f"a = CF.width * 0.5\nws = {{'x': [a], 'y': [a, 2.0], 'x': [3.0]}}[s]\n"
          f"return [{PART.format('w')} for w in ws]", "s: str = 'x'", [{"s": "x"}, {"s": "y"}, {"s": "z"}])
    _case(f"h = {{1: 0.5, 2: CF.height, 0: 1.5}}[n]\nreturn [{PART.format('h')}]", "n: int = 1",
          [{"n": 0}, {"n": 1}, {"n": 2}, {"n": 3}])


def test_comprehension_in_a_conditional_expression_runs_only_its_branch():
    # table trestle_base/1: xs = [... for x in ...] if flag else []
    _case(f"ps = [{PART.format('1.0 + i')} for i in range(n)] if flag else []\n"
          f"qs = [] if flag else [{PART.format('2.0 / i')} for i in range(n)]\nreturn ps + qs",
          "n: int = 2, flag: bool = True", [{"n": 2, "flag": True}, {"n": 0, "flag": False}, {"n": 3, "flag": False}])


def test_constant_table_only_iterated():
    # table four_leg_base_with_aprons/3: names = {(-1, -1): "a", ...}; ... for (sx, sz), name in names.items()
    table = "t = {(-1, 1): 'a', (1, 1): 'b', (-1, 1): 'c', (0, 2): 'd'}\n"
    _case(table + f"ps = [Part(1.0 + sx * CF.width, 1.0 + sz, 1.0, 0.0, 0.0, 0.0, name=n) for (sx, sz), n in t.items()]\n"
          f"for k in t:\n    ps.append({PART.format('2.0 + k[0]')})\nfor v in t.values():\n    ps.append({PART.format('3.0')})\n"
          f"return ps if n > 0 else []", "n: int = 1", [{"n": 1}, {"n": 0}])
    # read any other way, it is a dict the generator declines
    _case(table + f"t[(5, 5)] = 'e'\nreturn [{PART.format('1.0 + len(t)')}]", "n: int = 1", [{"n": 1}], fast=False)
