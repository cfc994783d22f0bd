"""Responses as models write them: every oddity is a diagnostic with a stable code, never a crash."""
import ast
import re
from pathlib import Path

import pytest

import shapedsl
from shapedsl.diagnostics import Severity
from shapedsl.frontend import preamble
from shapedsl.llm import parse, prompts

F = '''def seat(CF: CoordFrame, thickness: float = 0.2) -> List[Part]:
    """Description: a seat."""
    return [make_part("seat", CF.width, CF.height, CF.depth, CF.x_pos, CF.y_pos, CF.z_pos)]'''


def codes(ex):
    return [d.code for d in ex.diagnostics]


def test_plain_fence():
    ex = parse.extract_code("```python\n" + F + "\n```", "r", want={"seat"})
    assert ex.ok and ex.functions == ["seat"] and codes(ex) == []
    assert ex.code.strip() == F


def test_prose_and_several_fences_and_a_usage_example():
    text = ("Sure! Here it is:\n\n```python\nimport math\n" + F + "\n```\n\nAnd a helper:\n\n```py\n"
            "def _half(x):\n    return x / 2\n```\n\nUsage:\n\n```python\nparts = seat(CF)\nprint(len(parts))\n```")
    ex = parse.extract_code(text, "r", want={"seat"})
    assert ex.ok and ex.functions == ["seat", "_half"]
    assert {"LLM103", "LLM104", "LLM107"} <= set(codes(ex))
    assert "print(" not in ex.code and ex.code.startswith("import math\n")
    usage = next(d for d in ex.diagnostics if d.code == "LLM107")
    assert usage.span.line == text.splitlines().index("parts = seat(CF)") + 1


def test_preamble_redefined_is_dropped():
    text = ("```python\nclass Part:\n    def __init__(self, name):\n        self.name = name\n\n\n"
            "def make_part(name, w, h, d, x, y, z):\n    return Part(name)\n\n\n" + F + "\n```")
    ex = parse.extract_code(text, "r", want={"seat"})
    assert ex.ok and ex.functions == ["seat"]
    assert codes(ex).count("LLM105") == 2 and "class Part" not in ex.code


def test_truncated_output_drops_the_incomplete_definition():
    cut = F.splitlines()
    text = "```python\ndef _helper(x):\n    return x\n\n\n" + "\n".join(cut[:2]) + "\n    return [make_part(\"seat\", CF.width,\n"
    ex = parse.extract_code(text, "r", "length", want={"seat"})
    assert "LLM102" in codes(ex) and "LLM109" in codes(ex) and not ex.ok
    assert ex.functions == ["_helper"]


def test_defined_twice_and_not_asked_for():
    text = "```python\n" + F + "\n\n\n" + F.replace("0.2", "0.3") + "\n\n\ndef armrests(CF):\n    return []\n```"
    ex = parse.extract_code(text, "r", want={"seat"}, forbid=frozenset({"armrests"}))
    assert ex.ok and ex.functions == ["seat"] and "0.3" in ex.code and "armrests" not in ex.code
    assert {"LLM106", "LLM108"} <= set(codes(ex))


def test_bare_code_without_a_fence():
    ex = parse.extract_code("from interface import *\n\n" + F + "\n", "r", want={"seat"})
    assert ex.ok and ex.functions == ["seat"]


@pytest.mark.parametrize("text", ["", "I cannot help with that.", "```\n```", "```json\n[1]\n```", "```python\n",
                                  "```python\n```python\n```", "\x00\x01", "```python\n'''\n```", "(((("])
def test_no_code_is_an_error_never_a_crash(text):
    ex = parse.extract_code(text, "r", want={"seat"})
    assert not ex.ok and ex.diagnostics
    assert all(d.code.startswith("LLM") for d in ex.diagnostics)


def test_json_block():
    value, diags = parse.extract_json("Values:\n```json\n[{\"example\": 1, \"params\": {}}]\n```", "r")
    assert value == [{"example": 1, "params": {}}] and diags == []
    value, diags = parse.extract_json("```json\n[{\"example\": 1,\n```", "r")
    assert value is None and diags[0].code == "LLM110" and diags[0].span.line == 2
    assert parse.extract_json("nothing", "r")[1][0].code == "LLM110"


def test_prompts_are_files_with_every_slot_filled():
    assert "procedural modeller" in prompts.text("preamble.txt")
    text = prompts.render("repair.txt", diagnostics="x.py:1:1: error SD100: boom")
    assert "SD100" in text and "{{" not in text
    with pytest.raises(KeyError, match="needs diagnostics"):
        prompts.render("repair.txt")


# Import lines as models write them: the parser's verdict must be the compiler's on every one.
IMPORT_LINES = ["import math", "import math as m", "import random", "import typing", "from math import sqrt",
                "from math import sqrt as root, pi", "from typing import List", "from typing import List, Tuple",
                "from random import uniform", "from random import seed", "from math import nothing",
                "from math import *", "import os", "from os import path", "import numpy as np", "import math, os",
                "from __future__ import annotations", "import math.sqrt"]


def _compiler_codes(line):
    try:
        lib = shapedsl.compile_library(line + "\n")
    except shapedsl.CompileError as exc:
        return sorted(d.code for d in exc.diagnostics if d.is_error)
    return sorted(d.code for d in lib.diagnostics if d.is_error)


@pytest.mark.parametrize("line", IMPORT_LINES)
def test_the_parser_judges_imports_as_the_compiler_does(line):
    verdict = parse.judge_import(line)
    assert verdict is not None and not verdict.library
    assert sorted(d.code for d in verdict.errors) == _compiler_codes(line)


def test_imports_the_language_accepts_are_kept_and_others_carry_its_code():
    head = "from math import sqrt\nimport math as m\nfrom typing import List\nimport os\nfrom interface import *\n\n"
    ex = parse.extract_code("```python\n" + head + F + "\n```", "r", want={"seat"})
    assert ex.ok and ex.functions == ["seat"]
    assert ex.code.startswith("from math import sqrt\nimport math as m\nfrom typing import List\n\n\n")
    assert "import os" not in ex.code and "interface" not in ex.code
    rejected = [d for d in ex.diagnostics if d.code == "SD201"]
    assert len(rejected) == 1 and rejected[0].span.line == 5 and "dropped" in rejected[0].message
    assert rejected[0].severity is Severity.WARNING


def test_a_multi_line_import_is_kept_whole_without_the_comment_after_it():
    ex = parse.extract_code("```python\nfrom typing import (\n    List,\n    Tuple,\n)\n\n# the seat\n" + F + "\n```", "r")
    assert ex.code.startswith("from typing import (\n    List,\n    Tuple,\n)\n\n\n")
    shapedsl.compile_library(ex.code)


def test_library_imports_are_the_compilers_library_imports():
    assert parse.judge_import("from interface import *").library
    assert parse.judge_import("from library import seat, legs").library
    assert parse.judge_import("x = 1") is None and parse.judge_import("def f(): pass") is None


@pytest.mark.parametrize("name", sorted(preamble.documented()))
def test_every_documented_preamble_definition_is_dropped(name):
    kind = "class" if name[0].isupper() else "def"
    text = f"```python\n{kind} {name}(x):\n    pass\n\n\n" + F + "\n```"
    ex = parse.extract_code(text, "r", want={"seat"})
    assert codes(ex) == ["LLM105"] and ex.functions == ["seat"]
    assert "LLM105" not in codes(parse.extract_code(text.replace(name, "other_" + name), "r", want={"seat"}))


def _literal_sets(tree):
    for node in ast.walk(tree):
        if isinstance(node, (ast.Set, ast.Tuple, ast.List)):
            yield {e.value for e in node.elts if isinstance(e, ast.Constant) and isinstance(e.value, str)}


def test_llm_holds_no_list_of_the_languages_modules_or_preamble():
    """The language's rules live in the front end: a set of module or preamble names in llm/ is a second copy."""
    modules = {"math", "random", "typing"}
    names = set(preamble.documented())
    for path in sorted(Path(parse.__file__).parent.glob("*.py")):
        source = path.read_text(encoding="utf-8")
        for strings in _literal_sets(ast.parse(source)):
            assert len(strings & modules) < 2 and len(strings & names) < 2, (path.name, strings)
        assert not re.search(r"\(math\|random|\(typing\|", source), path.name
