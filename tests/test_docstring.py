"""The doc-string schema: fields, Valid options expressions, parameter types, ranges (in the
phrasings LLMs use), enum options and continuation lines."""
from __future__ import annotations

import pytest

from shapedsl import compile_library
from shapedsl.frontend.docstring import parse_docstring, split_top_level

DOC = '''
    Description: Vertical legs
        standing at the corners of the frame.
    Parts:
        legs: one leg at each corner.
        stretchers: optional bars.
        Valid options: [num_legs, num_legs + (2 if has_stretcher else 0), max(2, num_legs - 1)]
    Parameters:
        leg_width (float): leg side as a fraction of the frame width, range [0.02, 0.4].
        style (str): cross-section of the legs, one of "square", 'thin', "round".
        has_stretcher (bool): adds a bar between the front legs.
        num_legs (int): number of legs, range [3, 6].
        mode (str): how the legs are placed:
            "corner" puts them at the corners,
            "inset" moves them inwards.
        long_one (float): a long description that goes on
            and on, range [0.3, 0.7].
    Returns:
        the parts.
'''


@pytest.fixture(scope="module")
def doc():
    return parse_docstring(DOC, 10)


def test_fields_and_their_lines(doc):
    assert doc.fields == {"description", "parts", "parameters", "returns"}
    assert doc.field_lines["description"] == 11
    assert doc.field_lines["parts"] == 13
    assert doc.field_lines["parameters"] == 17
    assert doc.description == "Vertical legs standing at the corners of the frame."
    assert "one leg at each corner." in doc.parts


def test_valid_options_expressions_keep_text_and_line(doc):
    assert doc.valid_options == (("num_legs", 16), ("num_legs + (2 if has_stretcher else 0)", 16),
                                 ("max(2, num_legs - 1)", 16))
    assert doc.valid_options_line == 16


def test_parameters_types_lines_and_order(doc):
    assert list(doc.params) == ["leg_width", "style", "has_stretcher", "num_legs", "mode", "long_one"]
    assert [doc.params[n].type_text for n in doc.params] == ["float", "str", "bool", "int", "str", "float"]
    assert [doc.params[n].line for n in doc.params] == [18, 19, 20, 21, 22, 25]


def test_enum_options_in_both_quote_styles(doc):
    assert doc.params["style"].options == ("square", "thin", "round")
    assert doc.params["has_stretcher"].options == ()


def test_continuation_lines_join_the_parameter(doc):
    assert doc.params["mode"].options == ("corner", "inset")
    assert "moves them inwards" in doc.params["mode"].text
    assert doc.params["long_one"].range == (0.3, 0.7)
    assert doc.params["long_one"].text == "a long description that goes on and on, range [0.3, 0.7]."


def test_ranges(doc):
    assert doc.params["leg_width"].range == (0.02, 0.4)
    assert doc.params["num_legs"].range == (3.0, 6.0)
    assert doc.params["has_stretcher"].range is None


def _param(text: str, type_text: str = "float"):
    d = parse_docstring(f"\n    Parameters:\n        p ({type_text}): {text}\n", 1)
    return d.params["p"]


@pytest.mark.parametrize("text,rng", [
    ("leg side, range [0.02, 0.4].", (0.02, 0.4)),
    ("leg side, range (0.02, 0.4).", (0.02, 0.4)),
    ("height in [0.1, 0.5]", (0.1, 0.5)),
    ("height within [0.1, 0.5]", (0.1, 0.5)),
    ("count between 2 and 6.", (2.0, 6.0)),
    ("from 0.5 to 1.5 of the frame", (0.5, 1.5)),
    ("share (0.1, 0.9)", (0.1, 0.9)),
    ("share [0.1,0.9]", (0.1, 0.9)),
    ("share 0.2-0.8", (0.2, 0.8)),
    ("share 0.2 – 0.8", (0.2, 0.8)),
    ("share 1 to 3", (1.0, 3.0)),
    ("share 0.1..0.3", (0.1, 0.3)),
    ("Range: [0.02, 0.4]", (0.02, 0.4)),
    ("offset, range [-0.5, 0.5].", (-0.5, 0.5)),
    ("offset between -0.5 and 0.5", (-0.5, 0.5)),
    ("offset from -1 to 1", (-1.0, 1.0)),
    ("offset, -0.5 to 0.5.", (-0.5, 0.5)),
    ("offset -1 to 1", (-1.0, 1.0)),
    ("tiny, range [1e-3, 2.5e-1].", (0.001, 0.25)),
    ("range [.05, .5]", (0.05, 0.5)),
    ("thickness (default 0.05), range [0.01, 0.1].", (0.01, 0.1)),
    ("a 2-part rail, range [0.1, 0.2]", (0.1, 0.2)),
    ("reversed, range [0.5, 0.1].", None),
    ("no range here.", None),
])
def test_range_phrasings(text, rng):
    assert _param(text).range == rng


@pytest.mark.parametrize("text,options", [
    ('one of "square", "round".', ("square", "round")),
    ("one of 'square', 'round'.", ("square", "round")),
    ('either "a" or "b"; "a" is the default.', ("a", "b")),
    ('one of "a", "b" (the user\'s choice).', ("a", "b")),
    ('the leg\'s cross-section, one of "square", "round"; the frame\'s depth is unchanged.', ("square", "round")),
    ("no options given", ()),
])
def test_enum_option_phrasings(text, options):
    assert _param(text, "str").options == options


@pytest.mark.parametrize("header", ["Parameters:", "Params:", "Args:", "Arguments:", "parameters:", "- Parameters:"])
def test_parameter_section_aliases(header):
    d = parse_docstring(f"\n    Description: x\n    {header}\n        width (float): range [0.1, 0.2].\n", 1)
    assert "parameters" in d.fields
    assert d.params["width"].range == (0.1, 0.2)


@pytest.mark.parametrize("line", ["- width (float): w", "* width (float): w", "`width` (float): w",
                                  "width: w", "width - w"])
def test_parameter_line_styles(line):
    d = parse_docstring(f"\n    Parameters:\n        {line}\n", 1)
    assert "width" in d.params


@pytest.mark.parametrize("text,expected", [
    ("Valid options: [4]", (("4", 3),)),
    ("Valid options: [4, 5]", (("4", 3), ("5", 3))),
    ("Valid options: [num_slats + 2]", (("num_slats + 2", 3),)),
    ("Valid options: [2 * num_drawers]", (("2 * num_drawers", 3),)),
    ("valid options: [4, 6].", (("4", 3), ("6", 3))),
    ("Valid Options: [f(1, 2), 'a,b']", (("f(1, 2)", 3), ("'a,b'", 3))),
    ("- Valid options: [3]", (("3", 3),)),
])
def test_valid_options_forms(text, expected):
    d = parse_docstring(f"\n    Parts:\n        {text}\n", 1)
    assert d.valid_options == expected


def test_missing_fields():
    d = parse_docstring("Just a sentence.", 1)
    assert d.fields == frozenset()
    assert d.valid_options is None and d.description is None and d.parts is None
    assert d.params == {}


def test_split_top_level():
    assert split_top_level("a, (b, c), [d, e], 'f, g', \"h,\"") == ["a", "(b, c)", "[d, e]", "'f, g'", '"h,"']
    assert split_top_level("") == []


# ------------------------------------------------------------------ through the library API
LIB = '''from typing import List


def rails(CF: CoordFrame, num_rails: int = 2, has_cap: bool = False, width: float = 0.2,
          style: str = "flat") -> List[Part]:
    """
    Description: Horizontal rails stacked in the frame, with an optional cap.
    Parts:
        rails: the rails.
        Valid options: [num_rails + (1 if has_cap else 0)]
    Parameters:
        num_rails (int): number of rails, range [2, 5].
        has_cap (bool): adds a cap rail on top.
        width (float): rail width as a fraction of the frame width,
            range [0.1, 0.9].
        style (str): the rail's profile, one of "flat", "round".
    """
    n = num_rails + (1 if has_cap else 0)
    h = CF.height / n
    bottom = CF.y_pos - CF.height / 2
    return [make_part(style, CF.width, h, CF.depth, CF.x_pos, bottom + h * (i + 0.5), CF.z_pos) for i in range(n)]
'''


def test_signature_carries_doc_ranges_and_options():
    lib = compile_library(LIB, "rails.py")
    params = {p.name: p for p in lib.functions["rails"].signature.shape_params}
    assert params["num_rails"].range == (2.0, 5.0)
    assert params["width"].range == (0.1, 0.9)
    assert params["style"].options == ("flat", "round")
    assert params["has_cap"].options == ()


def test_valid_options_evaluate_with_parameters():
    lib = compile_library(LIB, "rails.py")
    assert lib.valid_options("rails") == [2]
    assert lib.valid_options("rails", num_rails=4, has_cap=True) == [5]
    for n in (2, 3, 5):
        for cap in (False, True):
            assert len(lib.call("rails", (1, 1, 1, 0, 0, 0), num_rails=n, has_cap=cap)) in \
                lib.valid_options("rails", num_rails=n, has_cap=cap)


# ------------------------------------------------------------------ issue 10 §2: LLM doc-string forms
# Each form as LLMs write it, and what must be read from it: (doc, valid options, {param: (range, options)}).
FORMS = {
    "google_args_with_types": ('''
    Description: legs.
    Parts:
        legs: the legs.
        Valid options: [4]
    Args:
        leg_width (float): side of a leg, from 0.05 to 0.2.
        style (str, optional): cross-section; one of "square" or "round". Defaults to "square".
    ''', ["4"], {"leg_width": ((0.05, 0.2), ()), "style": (None, ("square", "round"))}),
    "numbered_list": ('''
    Description: slats.
    Parts:
        slats: vertical slats. Valid options: [num_slats]
    Parameters:
        1. num_slats (int): how many slats, between 2 and 6.
        2. slat_width (float): width of one slat, 0.05-0.2 of the frame width.
    ''', ["num_slats"], {"num_slats": ((2, 6), ()), "slat_width": ((0.05, 0.2), ())}),
    "bulleted_markdown": ('''
    **Description:** a shelf unit.
    **Parts:**
    - shelves: horizontal boards.
    - Valid options: [num_shelves + 2].
    **Parameters:**
    - `num_shelves` (int): number of shelves, in [1, 5].
    • `board` (float): board thickness, min 0.02, max 0.1.
    ''', ["num_shelves + 2"], {"num_shelves": ((1, 5), ()), "board": ((0.02, 0.1), ())}),
    "valid_options_with_remark": ('''
    Description: base.
    Parts:
        legs, stretchers.
        Valid options: [4, 6] (6 when has_stretcher is True)
    Parameters:
        has_stretcher (bool): adds two stretchers.
    ''', ["4", "6"], {"has_stretcher": (None, ())}),
    "valid_options_prose": ('''
    Description: base.
    Parts:
        Valid options: 4 or 6.
    Parameters:
        has_stretcher (bool): adds two stretchers.
    ''', ["4", "6"], {}),
    "enum_valid_options_under_parameter": ('''
    Description: a back.
    Parts:
        Valid options: [3]
    Parameters:
        style (str): the top rail.
            Valid options: 'flat', 'curved' (curved looks older; "flat" is the default).
        height (float): share of the frame, ranges from 0.3 up to 0.9.
    ''', ["3"], {"style": (None, ("flat", "curved")), "height": ((0.3, 0.9), ())}),
    "enum_bracketed_mixed_quotes": ('''
    Description: a lamp.
    Parts:
        Valid options: [2].
    Parameters:
        shade (str): one of ["cone", 'drum', "globe"] (the designer's favourite is 'drum').
    ''', ["2"], {"shade": (None, ("cone", "drum", "globe"))}),
    "numpy_style": ('''
    Description: a table.

    Parts
    -----
    top and legs. Valid options: [5]

    Parameters
    ----------
    top : float - thickness of the top, at least 0.02 and at most 0.2.
    ''', ["5"], {"top": ((0.02, 0.2), ())}),
}


@pytest.mark.parametrize("name", sorted(FORMS))
def test_llm_docstring_form_is_read(name):
    text, valid, params = FORMS[name]
    doc = parse_docstring(text, 1)
    assert [t for t, _ in doc.valid_options] == valid
    assert not doc.problems
    for pname, (rng, options) in params.items():
        assert doc.params[pname].range == rng, pname
        assert doc.params[pname].options == options, pname


def test_unreadable_valid_options_is_a_problem_not_an_exception():
    doc = parse_docstring("Parts:\n    Valid options: [4, 6 (unclosed\n", 1)
    assert doc.valid_options is None
    assert doc.problems == ((2, "cannot read the part counts in 'Valid options: [4, 6 (unclosed'"),)


def test_library_with_any_docstring_loads(tmp_path):
    # load_library never refuses a file for its doc-string; check reports the problem
    from shapedsl import load_library
    from shapedsl.check import check_file
    src = '''from typing import List

def slab(CF: CoordFrame, style: str = "flat") -> List[Part]:
    """
    Description: a slab.
    Parts:
        Valid options: [one slab, or two]
    Parameters:
        style (str): flat or raised (no quotes).
    """
    return [make_part("s", CF.width, CF.height, CF.depth, CF.x_pos, CF.y_pos, CF.z_pos)]
'''
    p = tmp_path / "lib.py"
    p.write_text(src)
    lib = load_library(p)
    assert lib.valid_options("slab") is None           # validation does not prune by part count
    assert len(lib.call("slab", (1, 1, 1, 0, 0, 0))) == 1
    codes = {(d.code, d.span.line) for d in check_file(str(p)).diagnostics if d.is_error}
    assert codes == {("SD405", 7), ("SD404", 9)}
