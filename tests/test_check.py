"""``shapedsl.check``: the report (versioned JSON with stable keys, exit codes 0/1/2), the
doc-string schema checks, the dynamic probes (they stay inside documented ranges and options),
and interface stubs (declarations, never probed)."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from shapedsl.check import REPORT_VERSION, CheckReport, check_file, check_files, check_source
from shapedsl.diagnostics import CODES
from shapedsl.limits import Limits

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = sorted((ROOT / "examples").glob("*/library.py"))
INTERFACES = sorted((ROOT / "examples").glob("*/interface.py"))

LIB = '''from typing import List


def slab(CF: CoordFrame, t: float = 0.5, style: str = "flat", num: int = 2) -> List[Part]:
    """
    Description: Slabs stacked to fill the frame.
    Parts:
        slabs: num slabs.
        Valid options: [num]
    Parameters:
        t (float): share of the height taken by the bottom slab, range [0.2, 0.8].
        style (str): how the slabs are split, one of "flat", "raised".
        num (int): number of slabs, range [2, 4].
    """
    assert 0.2 <= t <= 0.8, "t outside its documented range"
    assert 2 <= num <= 4, "num outside its documented range"
    if style not in ("flat", "raised"):
        raise ValueError("unknown style " + style)
    h1 = CF.height * t
    if style == "raised":
        h1 = h1 * 0.5
    rest = (CF.height - h1) / (num - 1)
    bottom = CF.y_pos - CF.height / 2
    parts = [make_part("bottom", CF.width, h1, CF.depth, CF.x_pos, bottom + h1 / 2, CF.z_pos)]
    for i in range(num - 1):
        parts.append(make_part(f"slab_{i}", CF.width, rest, CF.depth, CF.x_pos, bottom + h1 + rest * (i + 0.5), CF.z_pos))
    return parts


def helper(x: float) -> float:
    return x * 2


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    return slab(G_CF, t=0.5)
'''

BROKEN = LIB.replace("    return x * 2\n", "    return x * undefined_thing\n")


def codes(report):
    return sorted({d.code for d in report.diagnostics})


# ------------------------------------------------------------------ report and exit codes
def test_clean_library_has_no_diagnostics_and_exit_code_0():
    report = check_source(LIB, "lib.py", probes=6)
    assert report.diagnostics == [], [d.header() for d in report.diagnostics]
    assert report.errors == 0 and report.warnings == 0


def test_probes_stay_inside_documented_ranges_and_options():
    # the function asserts its documented ranges: many probes, still no run-time error
    report = check_source(LIB, "lib.py", probes=40, seed=7)
    assert "SD506" not in codes(report)
    fr = {f.name: f for f in report.functions}["slab"]
    assert fr.probes_run >= 41 and fr.probes_failed == 0


def test_function_kinds():
    report = check_source(LIB, "lib.py", probes=0)
    assert {f.name: f.kind for f in report.functions} == {"slab": "library", "helper": "helper",
                                                            "sample_shape": "sampler"}
    fr = {f.name: f for f in report.functions}
    assert fr["helper"].probes_run == 0 and fr["sample_shape"].probes_run == 0


def test_json_report_is_versioned_with_stable_keys(tmp_path):
    good = tmp_path / "good.py"
    good.write_text(LIB)
    bad = tmp_path / "bad.py"
    bad.write_text(BROKEN)
    report = check_files([str(good), str(bad)], probes=2)
    data = json.loads(json.dumps(report.to_json()))
    assert data["shapedsl_check"] == REPORT_VERSION == 1
    assert set(data) == {"shapedsl_check", "exit_code", "summary", "files"}
    assert data["exit_code"] == 1
    assert data["summary"] == {"files": 2, "errors": 1, "warnings": 0}
    assert [set(f) for f in data["files"]] == [{"path", "errors", "warnings", "diagnostics", "functions"}] * 2
    good_j, bad_j = data["files"]
    assert good_j["path"] == str(good) and good_j["errors"] == 0
    assert {f["name"] for f in good_j["functions"]} == {"slab", "helper", "sample_shape"}
    assert set(good_j["functions"][0]) == {"name", "kind", "tier", "probes_run", "probes_failed",
                                            "value_sources", "skipped"}
    (d,) = bad_j["diagnostics"]
    assert set(d) == {"code", "severity", "file", "line", "col", "end_line", "end_col", "message", "hint"}
    assert (d["code"], d["severity"], d["file"], d["line"], d["col"]) == ("SD301", "error", str(bad), 31, 16)
    assert d["code"] in CODES


def test_json_report_is_deterministic(tmp_path):
    path = tmp_path / "lib.py"
    path.write_text(LIB.replace('Valid options: [num]', 'Valid options: [num, 3]'))
    a = json.dumps(check_files([str(path)], probes=5, seed=3).to_json(), sort_keys=True)
    b = json.dumps(check_files([str(path)], probes=5, seed=3).to_json(), sort_keys=True)
    assert a == b


def test_exit_codes(tmp_path):
    good = tmp_path / "good.py"
    good.write_text(LIB)
    bad = tmp_path / "bad.py"
    bad.write_text(BROKEN)
    missing = tmp_path / "missing.py"
    assert check_files([str(good)], probes=1).exit_code == 0
    assert check_files([str(bad)], probes=1).exit_code == 1
    assert check_files([str(good), str(bad)], probes=1).exit_code == 1
    assert check_files([str(missing)], probes=1).exit_code == 2
    assert check_files([str(bad), str(missing)], probes=1).exit_code == 2
    # warnings alone do not fail the check
    warned = tmp_path / "warned.py"
    warned.write_text(LIB + "\n\nprint(slab(CoordFrame(1, 1, 1, 0, 0, 0)))\n")
    report = check_files([str(warned)], probes=1)
    assert report.exit_code == 0 and report.files[0].warnings == 1


def test_missing_file_is_an_io_error_with_sd007(tmp_path):
    fr = check_file(str(tmp_path / "nope.py"))
    assert fr.io_error and [d.code for d in fr.diagnostics] == ["SD007"]
    assert fr.diagnostics[0].span.file == str(tmp_path / "nope.py")


def test_directory_is_an_io_error(tmp_path):
    assert check_files([str(tmp_path)], probes=0).exit_code == 2


def test_undecodable_file_is_exit_1(tmp_path):
    p = tmp_path / "latin1.py"
    p.write_bytes(b"X = '\xe9'\n")
    report = check_files([str(p)], probes=0)
    assert report.exit_code == 1
    assert [(d.code, d.span.line, d.span.col) for d in report.files[0].diagnostics] == [("SD001", 1, 6)]


def test_render_lists_each_file(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text(BROKEN)
    text = check_files([str(bad)], probes=0).render()
    assert f"{bad}:31:16: SD301 error: name 'undefined_thing' is not defined" in text
    assert "   31 |     return x * undefined_thing" in text
    assert "1 error(s)" in text


# ------------------------------------------------------------------ examples and interfaces
@pytest.mark.parametrize("path", EXAMPLES, ids=[p.parent.name for p in EXAMPLES])
def test_example_libraries_pass(path):
    fr = check_file(str(path), probes=3)
    assert fr.errors == 0, [d.header() for d in fr.diagnostics if d.is_error]
    assert all(f.kind in ("library", "helper", "sampler") for f in fr.functions)


@pytest.mark.parametrize("path", INTERFACES, ids=[p.parent.name for p in INTERFACES])
def test_interface_stubs_are_not_probed(path):
    fr = check_file(str(path), probes=3)
    assert fr.errors == 0, [d.header() for d in fr.diagnostics if d.is_error]
    assert fr.functions and all(f.kind == "interface" for f in fr.functions)
    assert all(f.probes_run == 0 for f in fr.functions)
    assert not [d for d in fr.diagnostics if d.code.startswith("SD5")]


@pytest.mark.parametrize("body", ["    ...\n", "    pass\n", ""])
def test_stub_bodies(body):
    src = LIB.split("    assert 0.2")[0] + body
    src = src.replace('Valid options: [num]', 'Valid options: [7]')   # would fail SD503 if probed
    report = check_source(src, "interface.py", probes=3)
    slab = {f.name: f for f in report.functions}["slab"]
    assert slab.kind == "interface" and slab.probes_run == 0
    assert report.errors == 0, [d.header() for d in report.diagnostics]


def test_stub_doc_strings_are_still_checked():
    src = LIB.split("    assert 0.2")[0].replace("        num (int): number of slabs, range [2, 4].\n", "") + "    ...\n"
    report = check_source(src, "interface.py", probes=3)
    assert codes(report) == ["SD403"]


# ------------------------------------------------------------------ schema details
def test_parameter_without_default_is_a_warning_and_still_probed():
    src = LIB.replace("t: float = 0.5", "t: float")
    report = check_source(src, "lib.py", probes=3)
    assert [(d.code, d.severity.value, d.span.line, d.span.col) for d in report.diagnostics] == \
        [("SD306", "warning", 4, 26)]
    fr = {f.name: f for f in report.functions}["slab"]
    assert fr.probes_run == 5 and fr.sources["t"] == "doc-string range [0.2, 0.8]"


def test_unannotated_parameter_rejects_the_function():
    # the interface is typed (issue 10 §4): the function is rejected, not probed
    src = LIB.replace("num: int = 2", "num=2")
    report = check_source(src, "lib.py", probes=1)
    assert [(d.code, d.severity.value) for d in report.diagnostics] == [("SD705", "error")]
    assert "contract" in report.functions[0].skipped


def test_frame_param_need_not_be_documented_and_may_be():
    src = LIB.replace("    Parameters:\n", "    Parameters:\n        CF (CoordFrame): the frame.\n")
    assert check_source(src, "lib.py", probes=1).diagnostics == []


def test_function_without_shape_parameters_needs_no_parameters_field():
    src = '''from typing import List


def block(CF: CoordFrame) -> List[Part]:
    """
    Description: Two halves.
    Parts:
        halves: left and right.
        Valid options: [2]
    """
    w = CF.width / 2
    return [Part(w, CF.height, CF.depth, CF.x_pos - w / 2, CF.y_pos, CF.z_pos),
            Part(w, CF.height, CF.depth, CF.x_pos + w / 2, CF.y_pos, CF.z_pos)]
'''
    assert check_source(src, "lib.py", probes=2).diagnostics == []


def test_enum_doc_with_apostrophes_is_not_an_error():
    src = LIB.replace('style (str): how the slabs are split, one of "flat", "raised".',
                      'style (str): the slab\'s profile, one of "flat", "raised"; the frame\'s depth is kept.')
    report = check_source(src, "lib.py", probes=2)
    assert report.errors == 0, [d.header() for d in report.diagnostics]


def test_valid_options_depending_on_parameters_are_checked_per_probe():
    src = LIB.replace("Valid options: [num]", "Valid options: [2]")
    report = check_source(src, "lib.py", probes=6)
    assert codes(report) == ["SD503"]
    d = [d for d in report.diagnostics if d.code == "SD503"][0]
    assert "num=" in d.message


def test_valid_options_that_raise():
    src = LIB.replace("Valid options: [num]", "Valid options: [num // 0]")
    report = check_source(src, "lib.py", probes=1)
    assert "SD405" in codes(report)


def test_probe_resource_limit_is_sd509():
    src = LIB.replace('    h1 = CF.height * t\n', '    h1 = CF.height * t\n    while True:\n        h1 = h1 + 0\n')
    report = check_source(src, "lib.py", probes=0, limits=Limits(steps=20_000))
    assert "SD509" in codes(report)
    assert "steps" in [d for d in report.diagnostics if d.code == "SD509"][0].message


def test_probe_bad_return_value_is_sd510():
    # a single Part the type inference sees is SD701 at load time; one it cannot see (through
    # an unannotated helper) is found by the probe
    src = LIB.replace("    return parts\n", "    return parts[0]\n")
    assert codes(check_source(src, "lib.py", probes=0)) == ["SD701"]
    src = LIB.replace("    return parts\n", "    return _same(parts[0])\n\n\ndef _same(x):\n    return x\n")
    assert "SD510" in codes(check_source(src, "lib.py", probes=0))


def test_each_probe_code_is_reported_once_per_function():
    src = LIB.replace("    h1 = CF.height * t\n", "    h1 = CF.height * t / (t - t)\n")
    report = check_source(src, "lib.py", probes=10)
    assert [d.code for d in report.diagnostics] == ["SD506"]
    assert {f.name: f for f in report.functions}["slab"].probes_failed >= 11


# ------------------------------------------------------------------ issue 10 §1: probe every function
def _fn(name: str, params: str, doc_params: str, body: str, valid: str = "[2]") -> str:
    return f'''
def {name}(CF: CoordFrame{params}) -> List[Part]:
    """
    Description: test function.
    Parts:
        p: parts.
        Valid options: {valid}
    Parameters:
{doc_params}    """
{body}
'''


_TWO = ("    h = CF.height / 2\n"
        "    return [make_part('a', CF.width, h, CF.depth, CF.x_pos, CF.y_pos - h / 2, CF.z_pos),\n"
        "            make_part('b', CF.width, h, CF.depth, CF.x_pos, CF.y_pos + h / 2, CF.z_pos)]")


def test_function_without_defaults_is_probed_and_its_division_by_zero_found():
    src = "from typing import List\n" + _fn(
        "split", ", share: float, count: int, style: str",
        "        share (float): share of the height, between 0.1 and 0.9.\n"
        "        count (int): how many, 2 to 6.\n"
        "        style (str): one of 'flat', 'round'.\n",
        "    h = CF.height / (count - count)\n" + _TWO)
    report = check_source(src, "lib.py", probes=3)
    assert report.errors
    (d,) = [d for d in report.diagnostics if d.code == "SD506"]
    assert (d.span.line, d.span.col) == (14, 9)        # the caret on the failing expression
    assert "ZeroDivisionError" in d.message
    fr = report.functions[0]
    assert fr.probes_run == 5
    assert fr.sources == {"share": "doc-string range [0.1, 0.9]", "count": "doc-string range [2, 6]",
                          "style": "doc-string options"}
    rendered = CheckReport([report]).render()
    assert "share from doc-string range [0.1, 0.9]" in rendered


def test_values_from_types_when_nothing_is_documented():
    src = "from typing import List\n" + _fn("f", ", a: float, n: int, flag: bool", "        none documented.\n", _TWO)
    fr = check_source(src, "lib.py", probes=2).functions[0]
    assert fr.sources == {"a": "type float: fraction of the frame in (0, 1)", "n": "type int: 1..8",
                          "flag": "type bool: both ways"}
    assert fr.probes_run == 4


def test_probes_are_seeded():
    src = "from typing import List\n" + _fn(
        "f", ", a: float", "        a (float): a share, in [0, 1].\n",
        "    assert a < 0.97, f'a={a}'\n" + _TWO)
    runs = [json.dumps(check_source(src, "lib.py", probes=30, seed=s).to_json(), sort_keys=True) for s in (1, 1, 2)]
    assert runs[0] == runs[1]
    assert runs[0] != runs[2]


def test_one_functions_errors_hide_nothing_of_the_others():
    bad_doc = _fn("first", ", a: float = 0.5", "        a (float): share, range [0.1, 0.9].\n", _TWO,
                  valid="[[2] (depends")       # unreadable Valid options: SD405 on this function only
    static = _fn("second", ", a: float = 0.5", "        a (float): share, range [0.1, 0.9].\n",
                 "    import os\n" + _TWO)      # a static error inside this function only
    runtime = _fn("third", ", a: float = 0.5", "        a (float): share, range [0.1, 0.9].\n",
                  "    x = 1 / 0\n" + _TWO)
    report = check_source("from typing import List\n" + bad_doc + static + runtime, "lib.py", probes=2)
    found = {(d.code, d.span.line) for d in report.diagnostics if d.is_error}
    assert ("SD201", 25) in found                       # second's static error
    assert ("SD506", 39) in found                       # third is still probed
    assert any(c == "SD405" for c, _ in found)          # first's doc-string
    frs = {f.name: f for f in report.functions}
    assert frs["first"].probes_run > 0                  # a doc-string error does not stop its probes
    assert frs["second"].probes_run == 0 and "has errors" in frs["second"].skipped
    assert frs["third"].probes_run > 0


def test_while_true_stops_after_one_probe_at_the_loop_line():
    src = "from typing import List\n" + _fn(
        "spin", ", n: int = 3", "        n (int): count, range [1, 5].\n",
        "    i = 0\n    while True:\n        i += 1\n    return []")
    report = check_source(src, "lib.py", probes=8, limits=Limits(steps=20_000))
    (d,) = [d for d in report.diagnostics if d.code == "SD509"]
    assert (d.span.line, d.span.col) == (13, 5) and "steps limit in this loop" in d.message
    assert report.functions[0].probes_run == 1


def test_disconnected_parts_name_their_groups():
    body = ("    w = CF.width / 5\n"
            "    return [make_part('left', w, CF.height, CF.depth, CF.x_pos - 2 * w, CF.y_pos, CF.z_pos),\n"
            "            make_part('right', w, CF.height, CF.depth, CF.x_pos + 2 * w, CF.y_pos, CF.z_pos)]")
    report = check_source("from typing import List\n" + _fn("pair", "", "", body), "lib.py", probes=0)
    (d,) = [d for d in report.diagnostics if d.code == "SD508"]
    assert "the parts form 2 separate groups" in d.message
    assert "{parts 0 (left)}; {parts 1 (right)}" in d.message


def test_file_without_library_function_is_an_error():
    report = check_source("def helper(x: float) -> float:\n    return x * 2\n", "lib.py", probes=1)
    assert [(d.code, d.severity.value) for d in report.diagnostics] == [("SD407", "error")]
    assert check_files.__name__ and report.errors == 1
    # a program file is checked by running it: no SD407
    prog = "def program() -> List[Part]:\n    return [make_part('a', 1, 1, 1, 0, 0, 0)]\n"
    assert not check_source(prog, "prog.py").diagnostics


def test_runtime_error_caret_is_on_the_failing_expression():
    src = "from typing import List\n" + _fn("slab", ", k: int = 2", "        k (int): count, range [1, 3].\n",
                                        "    w = CF.width\n    x = w / (k - k)\n" + _TWO)
    report = check_source(src, "lib.py", probes=1)
    (d,) = [d for d in report.diagnostics if d.code == "SD506"]
    line = src.split("\n").index("    x = w / (k - k)") + 1
    assert (d.span.line, d.span.col, d.span.end_col) == (line, 9, 19)
    assert "^^^^^^^^^^" in d.render(src)
