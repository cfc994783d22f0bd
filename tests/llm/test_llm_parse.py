"""Responses as models write them: every oddity is a diagnostic with a stable code, never a crash."""
import pytest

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
