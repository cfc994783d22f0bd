"""``random.<name>(...)`` in generated numba code: CPython's generator (:mod:`shapedsl.backends.numba.nbrandom`)
on the run's state ``rs``, which only sampler modules (``sampler``) thread through their
functions; a grid module declines any ``random`` call.

Each call draws exactly what ``random.Random(seed).<name>`` draws for the same arguments, and
is charged what the interpreter's ``_rng_method`` charges (``len(seq)`` for ``choice`` and
``choices``).  What has no exact translation here declines with its name.
"""
from __future__ import annotations

from shapedsl import ir
from shapedsl.ir import Scope
from shapedsl.backends.numba.types import NUM, Unsupported, conv, elem_of

# the names a generated module imports from shapedsl.backends.numba.nbrandom, as they are spelt there
IMPORTS = {"random": "rnd_random", "uniform": "rnd_uniform", "randint": "rnd_randint",
           "randrange": "rnd_randrange", "randrange1": "rnd_randrange1", "gauss": "rnd_gauss",
           "normalvariate": "rnd_normalvariate"}
HEADER = "from shapedsl.backends.numba.nbrandom import " + ", ".join(f"{k} as {v}" for k, v in IMPORTS.items()) + "\n" + \
    "from shapedsl.backends.numba.rt_sample import *\n"


def random_call(gen, node: ir.Call, attr: str) -> tuple[str, str]:
    """The code and codegen type of ``random.<attr>(...)`` (``gen``: the FunctionGen)."""
    if not gen.mod.sampler:
        raise Unsupported(f"random.{attr} outside a sampler", node.span)
    if attr == "choices":
        return _choices(gen, node)
    if node.keywords:
        raise Unsupported(f"random.{attr} with keyword arguments", node.span)
    codes = [_sequence(gen, a) if k == 0 and attr in _DRAWS else gen.expr(a) for k, a in enumerate(node.args)]
    if attr == "random" and not codes:
        return "rnd_random(rs)", "f"
    if attr == "shuffle" and len(codes) == 1:
        (c, t), = codes
        if not (isinstance(t, tuple) and t[0] == "A" and t[1] is not None or t == "L") or \
                not isinstance(node.args[0], ir.Name):
            raise Unsupported(f"random.shuffle of {t}", node.span)
        return f"rnd_shuffle({c}, rs, st)", "N"
    if attr == "sample" and len(codes) == 2:
        (c, t), (k, kt) = codes
        if not (isinstance(t, tuple) and t[0] == "A" and t[1] not in (None, "FS") or t == "L") or kt != "i":
            raise Unsupported(f"random.sample of {t}, {kt}", node.span)
        return f"rnd_sample({c}, {k}, rs, st)", t
    if attr == "triangular" and len(codes) in (0, 2, 3) and all(t == "f" for _, t in codes):
        # floats only: with ints CPython returns ``low`` itself where high == low
        args = [_float(c, t) for c, t in codes] or ["0.0", "1.0"]
        mode = (args[2], "True") if len(args) == 3 else ("0.0", "False")
        return f"rnd_triangular(rs, {args[0]}, {args[1]}, {mode[0]}, {mode[1]})", "f"
    if attr == "choice" and len(codes) == 1:
        (c, t), = codes
        et = elem_of(t)
        if et is None or et == "FS":
            raise Unsupported(f"random.choice of {t}", node.span)
        if isinstance(t, tuple) and t[0] == "T":
            if any(x != et for x in t[1]):
                raise Unsupported("random.choice of a tuple of mixed types", node.span)
            return f"rnd_tpick({c}, rs, st)", et
        return f"rnd_pick({c}, rs, st)", et
    if any(t not in NUM for _, t in codes):
        raise Unsupported(f"random.{attr} of a non-number", node.span)
    if attr in ("randint", "randrange"):
        if any(t not in ("i", "b") for _, t in codes):
            raise Unsupported(f"random.{attr} of a float", node.span)
        ints = [conv(c, t, "i") for c, t in codes]
        if attr == "randint" and len(ints) == 2:
            return f"rnd_randint(rs, {ints[0]}, {ints[1]})", "i"
        if attr == "randrange" and len(ints) == 1:
            return f"rnd_randrange1(rs, {ints[0]})", "i"
        if attr == "randrange" and len(ints) in (2, 3):
            step = ints[2] if len(ints) == 3 else "np.int64(1)"
            return f"rnd_randrange(rs, {ints[0]}, {ints[1]}, {step})", "i"
    if attr == "uniform" and len(codes) == 2:
        (a, at), (b, bt) = codes
        if at in ("i", "b") and bt in ("i", "b"):
            return f"rnd_uniform_ii(rs, {conv(a, at, 'i')}, {conv(b, bt, 'i')})", "f"
        return f"rnd_uniform(rs, {_float(a, at)}, {_float(b, bt)})", "f"
    if attr in ("gauss", "normalvariate") and len(codes) == 2:
        (a, at), (b, bt) = codes
        return f"rnd_{attr}(rs, {_float(a, at)}, {_float(b, bt)})", "f"
    raise Unsupported(f"random.{attr} with {len(codes)} arguments", node.span)


def _float(code: str, t: str) -> str:
    """A number as CPython's float arithmetic meets it: an int or bool converts exactly
    (while below 2**53, as the generated code's ints are checked to be)."""
    return code if t == "f" else (f"float({code})" if t in ("i", "b", "n") else code)


def _choices(gen, node: ir.Call) -> tuple[str, str]:
    """``choices(seq)``, ``choices(seq, weights)``, with ``weights=`` and a constant ``k=``."""
    args = list(node.args)
    kws = {k.name: k.value for k in node.keywords}
    if len(args) > 2 or set(kws) - {"weights", "k"} or (len(args) == 2 and "weights" in kws) or not args:
        raise Unsupported("random.choices with these arguments", node.span)
    k = kws.get("k")
    if k is not None and not (isinstance(k, ir.Const) and type(k.value) is int):
        raise Unsupported("random.choices with a computed k", node.span)
    if list(kws) != sorted(kws, key=("weights", "k").index) and len(kws) == 2:
        raise Unsupported("random.choices(k=..., weights=...) (argument order)", node.span)
    c, t = _sequence(gen, args[0])
    if not (isinstance(t, tuple) and t[0] == "A" and t[1] not in (None, "FS") or t == "L"):
        raise Unsupported(f"random.choices of {t}", node.span)
    weights = args[1] if len(args) == 2 else kws.get("weights")
    kcode = str(k.value if k is not None else 1)
    if weights is None:
        return f"rnd_choices({c}, {kcode}, rs, st)", t
    wc, wt = gen.expr(weights)
    if not (isinstance(wt, tuple) and wt[0] == "A" and wt[1] in NUM):
        raise Unsupported(f"random.choices weights of {wt}", node.span)
    return f"rnd_choices_w({c}, {wc}, {kcode}, rs, st)", t


# ------------------------------------------------------------------ module-level tables drawn from
_DRAWS = ("choice", "choices", "sample")
_KINDS = {str: "S", float: "f", int: "i"}


def _sequence(gen, node) -> tuple[str, str]:
    """The population of a draw: a module-level list or tuple of constants of one type that
    the module only ever draws from (``STYLES = ["a", "b"]`` ... ``random.choice(STYLES)``) is
    the literal of its value (the module's state is as loaded in every run); else the value."""
    if isinstance(node, ir.Name) and node.scope is Scope.GLOBAL:
        value = gen.mod.lib.state.globals.get(node.id)
        kinds = {type(v) for v in value} if type(value) in (list, tuple) else set()
        if len(kinds) == 1 and next(iter(kinds)) in _KINDS and _only_drawn_from(gen.mod, node.id):
            et = _KINDS[next(iter(kinds))]
            items = [gen.e_Const(ir.Const(v, node.span))[0] for v in value]
            return f"{gen.mod.seqlist(len(items), et)}({', '.join(items)})", ("A", et)
    return gen.expr(node)


def _only_drawn_from(mod, name: str) -> bool:
    """Whether every use of global ``name`` in the module is the population of a draw
    (nothing reads it otherwise, so nothing can change it or see its identity)."""
    memo = mod.drawn_only
    if name not in memo:
        module = mod.lib.module
        uses = draws = 0
        for tree in (tuple(module.functions.values()), tuple(c.value for c in module.constants)):
            for n in ir.walk(tree):
                if isinstance(n, ir.Name) and n.id == name:
                    uses += 1
                elif isinstance(n, ir.Call) and isinstance(n.func, ir.Attribute) and n.func.attr in _DRAWS \
                        and n.args and isinstance(n.args[0], ir.Name) and n.args[0].id == name \
                        and _is_random(mod, n.func.value):
                    draws += 1
        memo[name] = uses == draws
    return memo[name]


def _is_random(mod, node) -> bool:
    return isinstance(node, ir.Name) and node.scope is Scope.GLOBAL and \
        getattr(mod.lib.state.globals.get(node.id), "name", None) == "random"
