"""`shapedsl validate` on the console: skipped shape files and notes (applications that do not
compile, with the reason; calls on bad part indices) are printed, not only written to
report.json; one corrupt shape file is skipped, the others are validated, and the exit code
(1) says something was skipped."""
import json
import shutil
from pathlib import Path

import pytest
from click.testing import CliRunner

from shapedsl.cli import main

LAMP = Path(__file__).resolve().parents[2] / "examples" / "lamp"


@pytest.fixture
def seed(tmp_path):
    root = tmp_path / "lamp"
    root.mkdir()
    shutil.copy(LAMP / "interface.py", root)
    (root / "shapes").mkdir()
    for sid in ("lamp_a01", "lamp_a02"):
        shutil.copy(LAMP / "shapes" / f"{sid}.json", root / "shapes")
        shutil.copytree(LAMP / "applications" / sid, root / "applications" / sid)
    for impl in (LAMP / "implementations").iterdir():
        (root / "implementations" / impl.name).mkdir(parents=True)
        shutil.copy(impl / "0.py", root / "implementations" / impl.name)
    return root


def _validate(seed, out):
    return CliRunner().invoke(main, ["validate", "--seed", str(seed), "--out", str(out), "--jobs", "1",
                                     "--max-params", "50", "--reference"])


def test_notes_on_the_console_and_a_corrupt_shape_file_skipped(seed, tmp_path):
    (seed / "shapes" / "lamp_zz.json").write_text('{"id": "lamp_zz", "parts": [')
    (seed / "applications" / "lamp_zz").mkdir()           # applications of the skipped shape
    (seed / "applications" / "lamp_zz" / "0.py").write_text("from interface import *\n")
    (seed / "applications" / "lamp_a02" / "3.py").write_text("def program(parts_in_shape):\n    return [\n")
    (seed / "applications" / "lamp_a01" / "3.py").write_text(
        "from interface import *\n\n\ndef program(parts_in_shape: List[Part]) -> List[Part]:\n"
        "    return stacked_base(group_parts(parts_in_shape, [0, 99]), num_tiers=2, taper=0.4)\n")
    out = tmp_path / "out"
    res = _validate(seed, out)
    assert res.exit_code == 1, res.output
    assert "skipped: skipped shape file" in res.stderr and "lamp_zz.json" in res.stderr
    assert "malformed JSON" in res.stderr
    compile_note = next(line for line in res.stderr.splitlines() if "3.py: does not compile" in line)
    assert "lamp_a02" in compile_note and "SD" in compile_note          # the reason, with its code
    assert "group [0, 99] is not a set of valid part indices" in res.stderr
    report = json.loads((out / "report.json").read_text())
    assert sorted(report["shapes"]) == ["lamp_a01", "lamp_a02"]          # the run went on
    assert report["summary"]["shape_files_skipped"] == 1 and len(report["skipped"]) == 1
    again = _validate(seed, out)                                         # reused: same code, same lines
    assert again.exit_code == 1 and "reused" in again.stdout and "lamp_zz.json" in again.stderr


def test_clean_seed_exits_0(seed, tmp_path):
    res = _validate(seed, tmp_path / "out")
    assert res.exit_code == 0, res.output
    assert "skipped:" not in res.stderr
