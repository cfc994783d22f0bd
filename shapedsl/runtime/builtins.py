"""Built-in functions, methods and the ``math``/``random`` facades.

Each built-in delegates to CPython's own implementation, so results and exceptions are
CPython's; what shapedsl adds is the bookkeeping that keeps untrusted code bounded (every item
a built-in consumes is charged to the step budget, sizes are checked before work is done).
The lowering reads the name tables here to decide what is allowed; the interpreter reads the
implementations.  A built-in is called as ``impl(rt, args, kwargs)`` where ``rt`` is the
running interpreter (``rt.charge(n)``, ``rt.limits``, ``rt.call_value(f, args)``, ``rt.rng``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable

from shapedsl import steps as STEPS
from shapedsl.frontend import names
from shapedsl.ops import LimitExceeded, bounded_round, check_int, check_size
from shapedsl.values import FIELDS, CoordFrame, Part


@dataclass(frozen=True)
class Builtin:
    """A built-in callable value; ``pytype`` is set for the names that are also types.
    ``direct``: for a built-in whose impl, called with positional arguments only, is a plain
    Python function (then ``check_int`` on its result where the flag is set), that pair: the
    compiled path calls the function itself (``shapedsl.backends.compiled.calls``)."""
    name: str
    impl: Callable
    pytype: Any = None
    direct: Any = None

    def __repr__(self) -> str:
        return f"<built-in {self.name}>"


class Facade:
    """A read-only module (``math`` or ``random``): only whitelisted attributes exist."""

    def __init__(self, name: str, attrs: dict[str, Any]):
        self.name = name
        self.attrs = attrs

    def __repr__(self) -> str:
        return f"<module '{self.name}'>"


# ----------------------------------------------------------------- iteration under budget
def iterate(rt, obj):
    """An iterable over ``obj`` whose every item is charged to ``rt``'s step budget."""
    if isinstance(obj, (list, tuple, str, dict, range)):
        rt.charge(STEPS.ITEM * len(obj))
        return obj
    return _counted(rt, obj)


def _counted(rt, obj):
    for item in obj:
        rt.charge(STEPS.ITEM)
        yield item


def _key(rt, kwargs: dict) -> dict:
    if "key" in kwargs and kwargs["key"] is not None:
        fn = kwargs["key"]
        kwargs = dict(kwargs, key=lambda v: rt.call_value(fn, [v], {}, rt.span))
    return kwargs


def _only(kwargs: dict, allowed: tuple[str, ...], fname: str) -> None:
    for k in kwargs:
        if k not in allowed:
            raise TypeError(f"{fname}() got an unexpected keyword argument '{k}'")


# ----------------------------------------------------------------- functions
def _minmax(pyfn):
    def impl(rt, args, kwargs):
        _only(kwargs, ("key", "default"), pyfn.__name__)
        if len(args) == 1:
            args = (list(iterate(rt, args[0])),)
            items = args[0]
        else:
            rt.charge(STEPS.ITEM * len(args))
            items = args
        for item in items:
            rt.deep_check(item)
        return pyfn(*args, **_key(rt, kwargs))
    return impl


def _sum(rt, args, kwargs):
    _only(kwargs, ("start",), "sum")
    if not 1 <= len(args) <= 2:
        raise TypeError(f"sum() takes at most 2 arguments ({len(args)} given)")
    start = kwargs.get("start", args[1] if len(args) == 2 else 0)
    if isinstance(start, (str, list, tuple)):
        # CPython refuses str; lists and tuples it concatenates: do it item by item under the caps
        if isinstance(start, str):
            raise TypeError("sum() can't sum strings [use ''.join(seq) instead]")
    items = list(iterate(rt, args[0]))
    numbers = (int, bool, float)
    if type(start) in numbers and all(type(v) in numbers for v in items):
        if type(start) is float or any(type(v) is float for v in items):
            return sum(items, start)        # CPython's own float summation (compensated on 3.12+)
        total = start
        for v in items:                     # ints: exact, and each partial sum kept to int64
            total = check_int(total + v, rt.limits)
        return total
    total = start
    for item in items:
        if isinstance(total, (list, tuple)):
            rt.charge(STEPS.ITEM * len(total))      # list concatenation copies: O(n) each time
        total = total + item
        if type(total) is int:
            check_int(total, rt.limits)
        else:
            check_size(total, rt.limits)
    return total


def _direct(name: str, pyfn: Callable, checked: bool = False, allowed: tuple = (), pytype: Any = None,
            label: str = "") -> Builtin:
    """The built-in ``name`` that is ``pyfn`` of its arguments (keywords: only ``allowed``),
    its int result ``check_int``-ed where ``checked``; ``label`` names it in errors."""
    label = label or name

    def impl(rt, args, kwargs):
        _only(kwargs, allowed, label)
        return check_int(pyfn(*args, **kwargs), rt.limits) if checked else pyfn(*args, **kwargs)
    return Builtin(name, impl, pytype, (pyfn, checked))


def _bool(rt, args, kwargs):
    _only(kwargs, (), "bool")
    return bool(*args)


def _str(rt, args, kwargs):
    _only(kwargs, (), "str")
    if args:
        rt.deep_check(args[0])
        args = (plain(args[0]),) + tuple(args[1:])
    return check_size(str(*args), rt.limits)


_PLAIN = (int, float, bool, str, list, tuple, dict, type(None), Part, CoordFrame, range)


def plain(value):
    """What str() and f-strings may show of a value: iterators (zip, enumerate, generators,
    reversed) print memory addresses in CPython, which would make output differ between
    processes, so they show as '<zip object>'."""
    if isinstance(value, _PLAIN):
        return value
    return _Opaque(f"<{type(value).__name__} object>")


class _Opaque(str):
    def __repr__(self) -> str:
        return str(self)


def _consumer(pyfn, name, allowed=()):
    def impl(rt, args, kwargs):
        _only(kwargs, allowed, name)
        if args:
            items = iterate(rt, args[0])
            if pyfn is sorted:           # comparisons walk nested values in C: walk them first
                items = list(items)
                for item in items:
                    rt.deep_check(item)
            args = (items,) + tuple(args[1:])
        return check_size(pyfn(*args, **_key(rt, kwargs)), rt.limits)
    return impl


def _enumerate(rt, args, kwargs):
    _only(kwargs, ("start",), "enumerate")
    start = kwargs.get("start", args[1] if len(args) > 1 else 0)
    if type(start) is int and start != 0:
        return _checked_enumerate(rt, enumerate(*args, **kwargs))
    return enumerate(*args, **kwargs)


def _checked_enumerate(rt, it):
    for i, v in it:
        yield check_int(i, rt.limits), v


def _reversed(rt, args, kwargs):
    _only(kwargs, (), "reversed")
    return reversed(*args)


def _key_checked_pairs(rt, pairs):
    for p in pairs:
        if type(p) in (list, tuple) and len(p) == 2:
            rt.key_check(p[0])
        yield p


def _dict(rt, args, kwargs):
    if args:
        src = args[0]
        if type(src) is dict:
            for k in src:                   # hashed already; a copy reuses the hashes
                rt.key_check(k)
        else:
            src = _key_checked_pairs(rt, iterate(rt, src))
        args = (src,) + tuple(args[1:])
    return check_size(dict(*args, **kwargs), rt.limits)


def _isinstance(rt, args, kwargs):
    _only(kwargs, (), "isinstance")
    if len(args) != 2:
        raise TypeError(f"isinstance expected 2 arguments, got {len(args)}")
    obj, cls = args

    def pytype(c):
        if isinstance(c, Builtin) and c.pytype is not None:
            return c.pytype
        if isinstance(c, tuple):
            return tuple(pytype(x) for x in c)
        raise TypeError("isinstance() arg 2 must be a type, a tuple of types, or a union")
    return isinstance(obj, pytype(cls))


def _print(rt, args, kwargs):
    # print() is accepted (LLMs debug with it) but writes nothing: the sandbox has no output.
    for a in args:
        if isinstance(a, (list, tuple, dict)):
            rt.charge(STEPS.ITEM * len(a))
    return None


def _bind_box(name, args, kwargs, extra=()):
    allowed = FIELDS + extra
    if len(args) > len(allowed):
        raise TypeError(f"{name}() takes {len(allowed)} arguments but {len(args)} were given")
    bound = dict(zip(allowed, args))
    for k, v in kwargs.items():
        if k not in allowed:
            raise TypeError(f"{name}() got an unexpected keyword argument '{k}'")
        if k in bound:
            raise TypeError(f"{name}() got multiple values for argument '{k}'")
        bound[k] = v
    missing = [k for k in FIELDS if k not in bound]
    if missing:
        raise TypeError(f"{name}() missing {len(missing)} required positional argument"
                        f"{'s' if len(missing) > 1 else ''}: " + ", ".join(f"'{m}'" for m in missing))
    return bound


def _part(rt, args, kwargs):
    bound = _bind_box("Part", args, kwargs, ("name",))
    rt.count_part()
    return Part(*(bound[k] for k in FIELDS), name=bound.get("name"), origin=rt.current_origin())


def _frame(rt, args, kwargs):
    bound = _bind_box("CoordFrame", args, kwargs)
    return CoordFrame(*(bound[k] for k in FIELDS))


def _not_callable(name):
    def impl(rt, args, kwargs):
        raise TypeError(f"'{name}' cannot be called here")
    return impl


FUNCTIONS: dict[str, Builtin] = {b.name: b for b in (
    _direct("len", len),
    Builtin("min", _minmax(min)),
    Builtin("max", _minmax(max)),
    _direct("abs", abs, checked=True),
    _direct("round", bounded_round, checked=True, allowed=("ndigits",)),
    _direct("int", int, checked=True, allowed=("base",), pytype=int),
    _direct("float", float, pytype=float),
    Builtin("bool", _bool, bool),
    Builtin("str", _str, str),
    Builtin("sum", _sum),
    Builtin("any", _consumer(any, "any")),
    Builtin("all", _consumer(all, "all")),
    Builtin("sorted", _consumer(sorted, "sorted", ("key", "reverse"))),
    Builtin("list", _consumer(list, "list"), list),
    Builtin("tuple", _consumer(tuple, "tuple"), tuple),
    Builtin("dict", _dict, dict),
    _direct("range", range),
    # one positional argument: enumerate itself (a start goes through _checked_enumerate)
    Builtin("enumerate", _enumerate, None, (enumerate, False)),
    _direct("zip", zip, allowed=("strict",)),
    Builtin("reversed", _reversed),
    Builtin("isinstance", _isinstance),
    Builtin("print", _print),
    Builtin("Part", _part, Part),
    Builtin("CoordFrame", _frame, CoordFrame),
    Builtin("List", _not_callable("List"), list),
    Builtin("Tuple", _not_callable("Tuple"), tuple),
    Builtin("Dict", _not_callable("Dict"), dict),
    Builtin("Optional", _not_callable("Optional")),
)}

EXCEPTIONS = names.EXCEPTIONS
FORBIDDEN = names.FORBIDDEN


# ----------------------------------------------------------------- math and random
def _math_int(fn):
    def impl(rt, args, kwargs):
        _only(kwargs, (), fn.__name__)
        return check_int(fn(*args), rt.limits)
    return impl


def _math_fsum(rt, args, kwargs):
    _only(kwargs, (), "fsum")
    return math.fsum(iterate(rt, args[0]) if args else ())


MATH = Facade("math", {
    **{n: _direct(f"math.{n}", getattr(math, n), allowed=("rel_tol", "abs_tol") if n == "isclose" else (),
                  label=n) for n in names.MATH_FLOAT_FUNCTIONS},
    **{n: Builtin(f"math.{n}", _math_int(getattr(math, n))) for n in names.MATH_INT_FUNCTIONS},
    "fsum": Builtin("math.fsum", _math_fsum),
    **{n: getattr(math, n) for n in names.MATH_CONSTANTS},
})


def _rng_method(name, sized=False):
    def impl(rt, args, kwargs):
        gen = rt.rng
        if gen is None:
            raise RuntimeError("random is only available in samplers (call with seed=...)")
        if name in ("shuffle", "sample", "choice", "choices") and args:
            rt.charge(STEPS.ITEM * (len(args[0]) if hasattr(args[0], "__len__") else 1))
        if name in ("sample", "choices"):
            k = kwargs.get("k", args[1] if name == "sample" and len(args) > 1 else 1)
            if isinstance(k, int) and k > rt.limits.list_length:
                raise LimitExceeded("list_length", f"random.{name} k={k} exceeds the list limit")
        if name == "randrange" or name == "randint":
            return check_int(getattr(gen, name)(*args, **kwargs), rt.limits)
        return getattr(gen, name)(*args, **kwargs)
    return impl


RANDOM = Facade("random", {n: Builtin(f"random.{n}", _rng_method(n)) for n in names.RANDOM_FUNCTIONS})
FORBIDDEN_RANDOM = names.FORBIDDEN_RANDOM

MODULES = {"math": MATH, "random": RANDOM}


# ----------------------------------------------------------------- methods
def _m_call(name):
    def impl(rt, recv, args, kwargs):
        return getattr(recv, name)(*args, **kwargs)
    return impl


def _m_grow(name):
    def impl(rt, recv, args, kwargs):
        if name == "extend" and args:
            extra = args[0]
            if not isinstance(extra, (list, tuple, str, dict, range)):
                extra = list(iterate(rt, extra))
            else:
                rt.charge(STEPS.ITEM * len(extra))
            if len(recv) + len(extra) > rt.limits.list_length:
                raise LimitExceeded("list_length", f"list longer than {rt.limits.list_length} elements")
            args = (extra,)
        elif len(recv) + 1 > rt.limits.list_length:
            raise LimitExceeded("list_length", f"list longer than {rt.limits.list_length} elements")
        return getattr(recv, name)(*args, **kwargs)
    return impl


def _m_sort(rt, recv, args, kwargs):
    _only(kwargs, ("key", "reverse"), "sort")
    rt.charge(STEPS.ITEM * len(recv))
    for item in recv:                 # comparisons walk nested values in C: walk them first
        rt.deep_check(item)
    return recv.sort(*args, **_key(rt, kwargs))


def _m_keyed(name):
    """``dict.get`` / ``dict.pop``: the key is hashed (and compared) in C."""
    def impl(rt, recv, args, kwargs):
        if args:
            rt.key_check(args[0])
        return getattr(recv, name)(*args, **kwargs)
    return impl


def _m_replace(rt, recv, args, kwargs):
    if len(args) >= 2 and isinstance(args[0], str) and isinstance(args[1], str):
        worst = len(recv) + (len(recv) + 1) * len(args[1])
        if worst > rt.limits.string_length:
            count = recv.count(args[0]) if args[0] else len(recv) + 1
            if len(recv) + count * (len(args[1]) - len(args[0])) > rt.limits.string_length:
                raise LimitExceeded("string_length", "str.replace result too long")
    return recv.replace(*args, **kwargs)


def _m_join(rt, recv, args, kwargs):
    items = list(iterate(rt, args[0])) if args else []
    total = sum(len(s) for s in items if isinstance(s, str)) + len(recv) * max(0, len(items) - 1)
    if total > rt.limits.string_length:
        raise LimitExceeded("string_length", "str.join result too long")
    return recv.join(items, **kwargs)


def _m_charged(name):
    def impl(rt, recv, args, kwargs):
        rt.charge(STEPS.ITEM * len(recv))
        if name in ("index", "count", "remove") and not isinstance(recv, str):
            for a in args:
                rt.deep_check(a)      # equality (and the error message) walks the value
            for item in recv:
                rt.deep_check(item)
        return getattr(recv, name)(*args, **kwargs)
    return impl


METHODS: dict[type, dict[str, Callable]] = {
    str: {**{n: _m_charged(n) for n in names.STR_PLAIN_METHODS}, "replace": _m_replace, "join": _m_join,
          "split": _m_charged("split"), "rsplit": _m_charged("rsplit")},
    list: {"append": _m_grow("append"), "extend": _m_grow("extend"), "insert": _m_grow("insert"),
           "pop": _m_call("pop"), "index": _m_charged("index"), "count": _m_charged("count"),
           "copy": _m_charged("copy"), "reverse": _m_charged("reverse"), "sort": _m_sort,
           "remove": _m_charged("remove"), "clear": _m_call("clear")},
    tuple: {"index": _m_charged("index"), "count": _m_charged("count")},
    dict: {"get": _m_keyed("get"), "keys": _m_call("keys"), "values": _m_call("values"),
           "items": _m_call("items"), "copy": _m_charged("copy"), "pop": _m_keyed("pop"),
           "clear": _m_call("clear")},
}
METHOD_NAMES = names.METHOD_NAMES


def _check_vocabulary() -> None:
    """The tables here implement exactly the names the front end knows
    (:mod:`shapedsl.frontend.names`): a name added on one side only fails at import."""
    pairs = [("built-in functions", set(FUNCTIONS), names.FUNCTIONS)]
    pairs += [(f"{m} members", set(MODULES[m].attrs), names.MODULE_MEMBERS[m]) for m in MODULES]
    pairs += [(f"{t.__name__} methods", set(METHODS[t]), names.METHODS[t.__name__]) for t in METHODS]
    pairs.append(("modules", set(MODULES), set(names.IMPORTABLE) - {"typing"}))
    for what, implemented, known in pairs:
        if implemented != set(known):
            raise RuntimeError(f"shapedsl.runtime.builtins and shapedsl.frontend.names disagree on {what}: "
                               f"{sorted(set(implemented) ^ set(known))}")


_check_vocabulary()
