"""Definite assignment (shapedsl.analysis.bound): the locals a read may find unbound."""
import pytest

import shapedsl
from shapedsl.analysis.bound import maybe_unbound


def _unsafe(body: str, params: str = "a: int = 1") -> set:
    lines = "\n".join("    " + line for line in body.strip("\n").split("\n"))
    lib = shapedsl.compile_library(f"def f({params}):\n{lines}\n", "<bound>")
    return set(maybe_unbound(lib.module.functions["f"]))


@pytest.mark.parametrize("body,expected", [
    ("x = 1\nreturn x", set()),
    ("if a:\n    x = 1\nreturn x", {"x"}),
    ("if a:\n    x = 1\nelse:\n    x = 2\nreturn x", set()),
    ("if a == 1:\n    x = 1\nelif a == 2:\n    x = 2\nreturn x", {"x"}),
    ("if a:\n    return 0\nelse:\n    x = 2\nreturn x", set()),
    ("for i in range(a):\n    pass\nreturn i", {"i"}),
    ("for i in range(a):\n    y = i\nreturn 0", set()),
    ("for i in range(3):\n    if i == a:\n        break\nelse:\n    y = 1\nreturn y", {"y"}),
    ("while a:\n    z = 1\n    break\nreturn z", {"z"}),
    ("xs = [v for v in range(a)]\nreturn xs", set()),
    ("if a:\n    w = 2\ndef g():\n    return w\nreturn g()", {"w"}),
    ("w = 1\ndef g():\n    return w\nreturn g()", set()),
    ("def g():\n    return w\nw = 1\nreturn g()", set()),
    ("def g():\n    return w\nr = g()\nw = 1\nreturn r", {"w"}),
    ("x = 0\nx += a\nreturn x", set()),
])
def test_maybe_unbound(body, expected):
    assert _unsafe(body) == expected
