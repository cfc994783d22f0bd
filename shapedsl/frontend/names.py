"""The language's vocabulary: which names exist, as the front end sees them.

Built-in functions, exception classes, the members of ``math`` and ``random``, the methods of
each built-in type, the modules that may be imported, and the CPython built-ins the language
refuses (with why).  The front end resolves names against these sets; the runtime
(:mod:`shapedsl.runtime.builtins`) implements exactly these names and checks at import that its
tables cover them, no more and no less, so the two cannot drift apart.  Tools that need to know
what the language accepts (the LLM answer reader, the checker) read it here.
"""
from __future__ import annotations

# modules an ``import`` may name: typing's names are annotations only
IMPORTABLE = ("typing", "math", "random")

FUNCTIONS = frozenset({
    "len", "min", "max", "abs", "round", "int", "float", "bool", "str", "sum", "any", "all",
    "sorted", "list", "tuple", "dict", "range", "enumerate", "zip", "reversed", "isinstance",
    "print", "Part", "CoordFrame", "List", "Tuple", "Dict", "Optional",
})

EXCEPTIONS = frozenset({
    "ValueError", "TypeError", "IndexError", "KeyError", "ZeroDivisionError", "AssertionError",
    "RuntimeError", "NotImplementedError", "ArithmeticError", "Exception", "OverflowError",
    "AttributeError", "LookupError",
})

# Built-ins that exist in CPython but never in shapedsl, with why.
FORBIDDEN = {
    "eval": "runs arbitrary code", "exec": "runs arbitrary code", "compile": "runs arbitrary code",
    "open": "opens files", "getattr": "reaches arbitrary attributes", "setattr": "writes attributes",
    "delattr": "deletes attributes", "hasattr": "reaches arbitrary attributes",
    "vars": "exposes namespaces", "globals": "exposes namespaces", "locals": "exposes namespaces",
    "dir": "exposes namespaces", "input": "reads input", "breakpoint": "starts a debugger",
    "__import__": "imports modules", "type": "exposes classes (use isinstance)",
    "object": "exposes classes", "super": "classes are not supported", "memoryview": "raw memory",
    "help": "interactive", "exit": "stops the process", "quit": "stops the process",
    "id": "exposes addresses", "hash": "salted per process", "iter": "not supported",
    "next": "not supported", "callable": "not supported", "format": "use an f-string",
    "classmethod": "classes are not supported", "staticmethod": "classes are not supported",
    "property": "classes are not supported", "set": "sets are not supported",
    "frozenset": "sets are not supported", "bytes": "bytes are not supported",
    "bytearray": "bytes are not supported", "chr": "not supported", "ord": "not supported",
    "map": "use a list comprehension", "filter": "use a list comprehension",
    "pow": "use ** or math.pow", "divmod": "use // and %", "slice": "use a[i:j]",
}

MATH_FLOAT_FUNCTIONS = ("sqrt", "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh",
                        "tanh", "exp", "log", "log10", "log2", "log1p", "expm1", "pow", "fabs", "hypot",
                        "radians", "degrees", "copysign", "fmod", "isclose", "isfinite", "isinf",
                        "isnan", "remainder")
MATH_INT_FUNCTIONS = ("floor", "ceil", "trunc")
MATH_CONSTANTS = ("pi", "e", "tau", "inf", "nan")
RANDOM_FUNCTIONS = ("random", "uniform", "randint", "randrange", "choice", "choices", "shuffle",
                    "sample", "gauss", "normalvariate", "triangular", "betavariate", "expovariate",
                    "lognormvariate")

# the members of each facade module
MODULE_MEMBERS = {
    "math": frozenset(MATH_FLOAT_FUNCTIONS + MATH_INT_FUNCTIONS + ("fsum",) + MATH_CONSTANTS),
    "random": frozenset(RANDOM_FUNCTIONS),
}

FORBIDDEN_RANDOM = {"seed": "each sampler call is seeded by the caller",
                    "getstate": "generator state is private", "setstate": "generator state is private",
                    "getrandbits": "not supported", "SystemRandom": "not supported", "Random": "not supported"}

STR_PLAIN_METHODS = ("lower", "upper", "strip", "lstrip", "rstrip", "startswith", "endswith", "title",
                     "capitalize", "isdigit", "isalpha", "find", "count", "index")

# the methods of each built-in type
METHODS = {
    "str": frozenset(STR_PLAIN_METHODS + ("replace", "join", "split", "rsplit")),
    "list": frozenset(("append", "extend", "insert", "pop", "index", "count", "copy", "reverse", "sort",
                       "remove", "clear")),
    "tuple": frozenset(("index", "count")),
    "dict": frozenset(("get", "keys", "values", "items", "copy", "pop", "clear")),
}
METHOD_NAMES = frozenset(n for table in METHODS.values() for n in table)
