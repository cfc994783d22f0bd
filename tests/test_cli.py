"""The ``shapedsl`` command line: ``check`` (text and ``--json``) and ``run``, through click's
CliRunner and once as a real subprocess."""
from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

from shapedsl.cli import main

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = sorted((ROOT / "examples").glob("*/library.py"))
CHAIR_PROGRAM = ROOT / "examples" / "chair" / "programs" / "chair_2248.py"
PROGRAMS = sorted((ROOT / "examples").glob("*/programs/*.py"))
SHAPEDSL = Path(sys.executable).parent / "shapedsl"

BROKEN = "from typing import List\n\n\ndef f(x: int) -> int:\n    import os\n    return x\n"


def invoke(*args):
    result = CliRunner().invoke(main, list(args))
    return result


def no_traceback(text: str) -> None:
    assert "Traceback" not in text
    assert not re.search(r'File ".*", line \d+', text)


@pytest.fixture
def broken(tmp_path):
    p = tmp_path / "broken.py"
    p.write_text(BROKEN)
    return p


# ------------------------------------------------------------------ check
@pytest.mark.parametrize("path", EXAMPLES, ids=[p.parent.name for p in EXAMPLES])
def test_check_examples_exit_0(path):
    result = invoke("check", "--probes", "2", str(path))
    assert result.exit_code == 0, result.output
    assert f"{path}: ok" in result.output
    no_traceback(result.output)


def test_check_all_examples_at_once():
    result = invoke("check", "--probes", "1", *map(str, EXAMPLES))
    assert result.exit_code == 0, result.output


def test_check_broken_file_exit_1_with_location_line_and_caret(broken):
    result = invoke("check", str(broken))
    assert result.exit_code == 1
    out = result.output
    assert re.search(rf"^{re.escape(str(broken))}:5:\d+: SD201 error: .+$", out, re.M), out
    lines = out.splitlines()
    i = next(k for k, line in enumerate(lines) if ": SD201 error: " in line)
    assert lines[i + 1] == "    5 |     import os"
    col = int(lines[i].split(":")[2])
    caret = lines[i + 2]
    assert caret.startswith("      | ") and caret[len("      | ") + col - 1] == "^"
    assert "1 error(s)" in out
    no_traceback(out)


def test_check_syntax_error(tmp_path):
    p = tmp_path / "syntax.py"
    p.write_text("def f(x: int) -> int\n    return x\n")
    result = invoke("check", str(p))
    assert result.exit_code == 1
    assert f"{p}:1:21: SD101 error: " in result.output
    assert "    1 | def f(x: int) -> int" in result.output
    no_traceback(result.output)


def test_check_missing_file_exit_2_without_traceback(tmp_path):
    result = invoke("check", str(tmp_path / "nope.py"))
    assert result.exit_code == 2
    assert "SD007" in result.output
    no_traceback(result.output)
    assert result.exception is None or isinstance(result.exception, SystemExit)


def test_check_missing_and_good_file_exit_2(tmp_path):
    result = invoke("check", str(EXAMPLES[0]), str(tmp_path / "nope.py"))
    assert result.exit_code == 2


def test_check_without_files_is_a_usage_error():
    result = invoke("check")
    assert result.exit_code == 2
    no_traceback(result.output)


def test_check_json(broken):
    result = invoke("check", "--json", "--probes", "1", str(broken), str(EXAMPLES[0]))
    assert result.exit_code == 1
    data = json.loads(result.output)
    assert data["shapedsl_check"] == 1
    assert data["exit_code"] == 1
    assert data["summary"]["files"] == 2 and data["summary"]["errors"] == 1
    (d,) = data["files"][0]["diagnostics"]
    assert (d["code"], d["severity"], d["line"]) == ("SD201", "error", 5)


def test_check_json_clean_and_missing(tmp_path):
    result = invoke("check", "--json", "--probes", "1", str(EXAMPLES[0]))
    assert result.exit_code == 0
    assert json.loads(result.output)["exit_code"] == 0
    result = invoke("check", "--json", str(tmp_path / "nope.py"))
    assert result.exit_code == 2
    data = json.loads(result.output)
    assert data["exit_code"] == 2 and data["files"][0]["diagnostics"][0]["code"] == "SD007"


def test_check_bad_probes_option():
    result = invoke("check", "--probes", "-1", str(EXAMPLES[0]))
    assert result.exit_code == 2
    no_traceback(result.output)


# ------------------------------------------------------------------ run
def test_run_program_prints_parts_json():
    path = CHAIR_PROGRAM if CHAIR_PROGRAM.exists() else PROGRAMS[0]
    result = invoke("run", str(path))
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert set(data) == {"parts"} and data["parts"]
    for p in data["parts"]:
        assert set(p) == {"label", "function", "center", "size"}
        assert len(p["center"]) == 3 and len(p["size"]) == 3
        assert all(s > 0 for s in p["size"])


def test_run_one_library_function():
    result = invoke("run", str(ROOT / "examples" / "chair" / "library.py"), "-f", "four_leg_base",
                    "--frame", "0.6,0.45,0.6,0,-0.27,0", "-p", "stretcher_style='none'", "-p", "leg_width=0.1")
    assert result.exit_code == 0, result.output
    parts = json.loads(result.output)["parts"]
    assert len(parts) == 4 and {p["function"] for p in parts} == {"four_leg_base"}
    assert parts[0]["size"][0] == pytest.approx(0.06)


def test_run_user_error_exit_1_without_traceback(tmp_path):
    p = tmp_path / "prog.py"
    p.write_text("from typing import List\n\n\ndef program() -> List[Part]:\n    return [Part(1, 1, 1, 0, 0, 0)][3]\n")
    result = invoke("run", str(p))
    assert result.exit_code == 1
    assert "IndexError" in result.output
    no_traceback(result.output)


def test_run_compile_error_exit_1_and_shows_the_line(tmp_path):
    p = tmp_path / "prog.py"
    p.write_text("def program():\n    import os\n    return []\n")
    result = invoke("run", str(p))
    assert result.exit_code == 1
    assert "SD201" in result.output
    assert "    2 |     import os" in result.output
    no_traceback(result.output)


def test_run_undefined_name_is_a_name_error_where_cpython_raises_it(tmp_path):
    p = tmp_path / "prog.py"
    p.write_text("def program():\n    if False:\n        return nope\n    return [make_part('a', 1, 1, 1, 0, 0, 0)]\n")
    result = invoke("run", str(p))
    assert result.exit_code == 0, result.output
    p.write_text("def program():\n    return nope\n")
    result = invoke("run", str(p))
    assert result.exit_code == 1
    assert "NameError" in result.output and "name 'nope' is not defined" in result.output
    no_traceback(result.output)


def test_run_missing_file_exit_2(tmp_path):
    result = invoke("run", str(tmp_path / "nope.py"))
    assert result.exit_code == 2
    no_traceback(result.output)


def test_run_bad_options_exit_2():
    lib = str(ROOT / "examples" / "chair" / "library.py")
    for args in (["--frame", "1,2"], ["-p", "nonsense"]):
        result = invoke("run", lib, "-f", "four_leg_base", *args)
        assert result.exit_code == 2, (args, result.output)
        no_traceback(result.output)


# ------------------------------------------------------------------ the real executable
def test_real_subprocess(broken):
    exe = str(SHAPEDSL) if SHAPEDSL.exists() else None
    cmd = [exe] if exe else [sys.executable, "-m", "shapedsl.cli"]
    ok = subprocess.run(cmd + ["check", "--probes", "1", str(EXAMPLES[0])], capture_output=True, text=True,
                        timeout=60, cwd=ROOT)
    assert ok.returncode == 0, ok.stdout + ok.stderr
    bad = subprocess.run(cmd + ["check", str(broken)], capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert bad.returncode == 1
    assert f"{broken}:5:" in bad.stdout and "SD201 error" in bad.stdout
    assert "    5 |     import os" in bad.stdout
    no_traceback(bad.stdout + bad.stderr)
    missing = subprocess.run(cmd + ["check", str(broken.parent / "nope.py")], capture_output=True, text=True,
                             timeout=60, cwd=ROOT)
    assert missing.returncode == 2
    no_traceback(missing.stdout + missing.stderr)
    js = subprocess.run(cmd + ["check", "--json", "--probes", "0", str(broken)], capture_output=True, text=True,
                        timeout=60, cwd=ROOT)
    assert json.loads(js.stdout)["shapedsl_check"] == 1


# ------------------------------------------------------------------ issue 10 §6: parameters at the boundary
CHAIR_LIB = str(ROOT / "examples" / "chair" / "library.py")


@pytest.mark.parametrize("args, message", [
    (["-p", "leg_widht=0.1"], "has no parameter 'leg_widht' (its parameters are: leg_width, leg_depth"),
    (["-p", "leg_width=0.1", "-p", "leg_width=0.2"], "--param leg_width is given twice"),
    (["-p", "leg_width=thick"], "parameter 'leg_width' expects float, got str 'thick'"),
    (["-p", "leg_width=nan"], "parameter 'leg_width' must be a finite number, got nan"),
    (["-p", "leg_width=-inf"], "parameter 'leg_width' must be a finite number, got -inf"),
    (["-p", "stretcher_style=wavy"], "parameter 'stretcher_style' must be one of 'none', 'side', 'h', 'box'"),
    (["-p", "leg_width=" + "[" * 100_000], "value longer than 1000 characters"),
    (["-p", "leg_width=[[[[[[1]]]]]]"], "parameter values are numbers, True/False or strings"),
    (["-p", "leg_width=" + "(" * 500 + ")" * 500], "parameter values are numbers, True/False or strings"),
    (["-p", "leg_width=" + "1" * 5000], "value longer than 1000 characters"),
    (["--frame", "0,1,1,0,0,0"], "--frame '0,1,1,0,0,0': width must be > 0, got 0"),
    (["--frame", "1,1,1,0,nan,0"], "y_pos must be finite"),
])
def test_run_parameters_are_checked_before_the_code_runs(args, message):
    result = invoke("run", CHAIR_LIB, "-f", "four_leg_base", *args)
    assert result.exit_code == 2, result.output
    assert message in result.output
    assert "part 0" not in result.output
    no_traceback(result.output)


def test_run_cli_values_are_literals_and_out_of_range_is_a_warning():
    result = invoke("run", CHAIR_LIB, "-f", "four_leg_base", "-p", "stretcher_style=none", "-p", "leg_width=0.5")
    assert result.exit_code == 0, result.output
    assert "warning: four_leg_base(): leg_width=0.5 is outside its documented range [0.04, 0.3]" in result.output
    assert len(json.loads(result.output[result.output.index("{"):])["parts"]) == 4
    lib = str(ROOT / "examples" / "chair" / "library.py")
    result = invoke("run", lib, "-f", "ladder_back", "-p", "num_rungs=4")
    assert result.exit_code == 0, result.output
    result = invoke("run", lib, "-f", "ladder_back", "-p", "num_rungs=four")
    assert result.exit_code == 2 and "parameter 'num_rungs' expects int, got str 'four'" in result.output
