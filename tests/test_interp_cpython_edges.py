"""Interpreter edges where CPython's behaviour had to be decided (issue 15): each case under the
reference interpreter and the compiled path, against CPython where CPython ends."""
import pytest

import shapedsl
from shapedsl import CoordFrame, Limits

CF = CoordFrame(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)
HEAD = "from typing import List\nimport math\n\n"


def _fn(body: str, params: str = "") -> str:
    lines = "\n".join("    " + line for line in body.strip("\n").split("\n"))
    return f"def f(CF: CoordFrame{', ' + params if params else ''}) -> List[Part]:\n    \"\"\"Case.\"\"\"\n{lines}\n"


def _engines(src):
    lib = shapedsl.compile_library(src, "<edge>")
    for engine in ("interpreter", "compiled"):
        lib.engine = engine
        yield engine, lib


def test_augmented_list_add_of_a_non_iterable_is_a_user_type_error():
    src = HEAD + _fn("xs = []\nxs += n\nreturn [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]", "n: int = 3")
    for engine, lib in _engines(src):
        with pytest.raises(shapedsl.UserCodeError) as info:
            lib.call("f", CF)
        assert info.value.error_type == "TypeError", engine
        assert ":5:" in str(info.value)


def test_augmented_list_add_of_a_generator_over_itself_stops_at_a_limit():
    # CPython never ends (the generator sees every item extend adds)
    src = HEAD + _fn("xs = [1.0]\nxs += (v for v in xs)\nreturn [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]")
    for engine, lib in _engines(src):
        with pytest.raises(shapedsl.ResourceLimitError) as info:
            lib.call("f", CF, limits=Limits(list_length=500))
        assert info.value.resource == "list_length", engine


def test_augmented_list_add_of_a_generator_extends_lazily():
    src = HEAD + _fn("xs = [1.0, 2.0]\nxs += (v * 2 for v in xs if len(xs) < 5)\n"
                     "return [Part(float(len(xs)), sum(xs), 1.0, 0.0, 0.0, 0.0)]")
    ns: dict = {}
    exec(src.replace("CF: CoordFrame", "CF").replace(" -> List[Part]", "").replace("from typing import List\n", ""),
         {"Part": lambda *a: a, "math": __import__("math")}, ns)
    expected = ns["f"](None)[0]
    for engine, lib in _engines(src):
        p = lib.call("f", CF)[0]
        assert (p.width, p.height) == expected[:2], engine


def test_module_constant_computed_by_a_helper_runs():
    src = HEAD + "def _h(v):\n    return v * 2\n\nBASE = _h(0.3)\n\n" + \
        _fn("return [Part(BASE, 1.0, 1.0, 0.0, 0.0, 0.0)]")
    for engine, lib in _engines(src):
        assert lib.call("f", CF)[0].width == 0.6, engine


def test_module_example_call_that_nothing_reads_is_not_run():
    src = HEAD + _fn("return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]") + "\nparts = f(CoordFrame(1, 1, 1, 0, 0, 0))\n"
    lib = shapedsl.compile_library(src, "<edge>")
    assert any(d.code == "SD208" for d in lib.diagnostics)
    # a function's own local of the same name does not count as a read
    src2 = HEAD + _fn("parts = []\nparts.append(Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0))\nreturn parts") + \
        "\nparts = f(CF)\n"
    lib2 = shapedsl.compile_library(src2, "<edge>")
    assert any(d.code == "SD208" for d in lib2.diagnostics)
    assert len(lib2.call("f", CF)) == 1


def test_identity_of_equal_numbers_is_rejected_and_none_allowed():
    with pytest.raises(shapedsl.CompileError) as info:
        shapedsl.compile_library(HEAD + _fn("x = 1.5\ny = 1.5\nreturn [Part(2.0 if x is y else 1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]"),
                                 "<edge>")
    assert "SD200" in str(info.value) and "'is'" in str(info.value)
    src = HEAD + _fn("x = None\nreturn [Part(2.0 if x is None and x is not True else 1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]")
    for engine, lib in _engines(src):
        assert lib.call("f", CF)[0].width == 2.0, engine


def test_small_step_limits_bind():
    src = HEAD + _fn("t = 0\nfor i in range(n):\n    t += i\nreturn [Part(1.0 + t, 1.0, 1.0, 0.0, 0.0, 0.0)]", "n: int = 50")
    for engine, lib in _engines(src):
        with pytest.raises(shapedsl.ResourceLimitError):
            lib.call("f", CF, limits=Limits(steps=40))
        assert lib.call("f", CF, n=5, limits=Limits(steps=40))
