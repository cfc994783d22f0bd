"""Issue 9 through the command line: what reaches a library as a CLI parameter, and what
``check --allow-python`` reports, ends in a clean message and a usage or check exit code, never
an internal error (exit 3) or a hang."""
from __future__ import annotations

import re

from click.testing import CliRunner

from shapedsl.cli import main

ROUNDER = '''from typing import List


def f(CF: CoordFrame, n: int = -1) -> List[Part]:
    """
    Description: a box whose width is 1 + round(123456789, n).
    Parts:
        box: the box.
        Valid options: [1]
    Args:
        n (int): the digits to round to, from -20 to 0.
    """
    return [Part(CF.width + round(123456789, n), CF.height, CF.depth, CF.x_pos, CF.y_pos, CF.z_pos)]
'''


def invoke(*args):
    result = CliRunner().invoke(main, list(args))
    assert "Traceback" not in result.output and "internal error" not in result.output
    assert not re.search(r'File ".*", line \d+', result.output)
    return result


def test_round_with_huge_negative_digits_from_p(tmp_path):
    lib = tmp_path / "rounder.py"
    lib.write_text(ROUNDER)
    result = invoke("run", str(lib), "-f", "f", "-p", "n=-999999999999999999", "--frame", "1,1,1,0,0,0")
    assert result.exit_code == 0, result.output


def test_deeply_nested_literal_in_p_is_a_clean_usage_error(tmp_path):
    lib = tmp_path / "rounder.py"
    lib.write_text(ROUNDER)
    for value in ("[" * 900 + "]" * 900, "'a' + " + "-" * 900 + "'b'", "(" * 500 + "1" + ")" * 500):
        result = invoke("run", str(lib), "-f", "f", "-p", f"n={value}")
        assert result.exit_code == 2, result.output


DEFAULT_OUTSIDE = '''from typing import List


def f(CF: CoordFrame, k: float = (lambda: 1.0)()) -> List[Part]:
    """
    Description: one box filling the frame.
    Parts:
        box: the box.
        Valid options: [1]
    Args:
        k (float): unused, from 0.5 to 2.
    """
    return [Part(CF.width, CF.height, CF.depth, CF.x_pos, CF.y_pos, CF.z_pos)]
'''


def test_check_allow_python_reports_a_function_whose_default_is_outside_the_subset(tmp_path):
    lib = tmp_path / "lib.py"
    lib.write_text(DEFAULT_OUTSIDE)
    result = invoke("check", "--allow-python", str(lib))
    assert re.search(r"functions: f \[library, python", result.output), result.output
    strict = invoke("check", str(lib))
    assert strict.exit_code == 1 and "SD200" in strict.output and "functions: f [" in strict.output


def test_long_operator_chain_in_the_python_tier_checks_cleanly(tmp_path):
    chain = " + ".join(["0.001"] * 600)
    lib = tmp_path / "chain.py"
    lib.write_text(DEFAULT_OUTSIDE.replace("(lambda: 1.0)()", "1.0").replace(
        "    return [Part(", f"    try:\n        w = {chain}\n    except ValueError:\n        w = 0.0\n    return [Part(")
    )
    result = invoke("check", "--allow-python", str(lib))
    assert result.exit_code in (0, 1) and re.search(r"functions: f \[library, python", result.output), result.output
