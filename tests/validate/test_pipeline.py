"""Validation end to end on the shipped lamp seed set (small): the fast path and the reference
path give the same errors, grounded implementations are kept and broken ones dropped, the
outputs check and run, and unchanged inputs are reused."""
import json
import shutil
from pathlib import Path

import pytest

import shapedsl
from shapedsl.check import check_file
from shapedsl.validate.pipeline import Options, validate
from shapedsl.validate.runner import run_validate

ROOT = Path(__file__).resolve().parents[2]
LAMP = ROOT / "examples" / "lamp"


@pytest.fixture(scope="module")
def fast():
    return validate(LAMP, Options(max_params=300))


def test_fast_and_reference_paths_agree(fast):
    ref = validate(LAMP, Options(max_params=300, fast=False))
    for name, fr in fast.functions.items():
        other = ref.functions[name]
        assert fr.chosen == other.chosen and fr.validated == other.validated
        for a, b in zip(fr.impls, other.impls):
            assert a.best_errors == pytest.approx(b.best_errors, abs=1e-12), (name, a.name)


def test_broken_proposals_lose(fast):
    # per examples/lamp/README.md: segmented_pole 1 and 2 leave the frame; chandelier_arms 1 crashes
    pole = fast.functions["segmented_pole"]
    assert pole.validated and pole.chosen in ("0", "3")
    assert pole.impl("1").groups_valid == 0 and pole.impl("2").groups_valid == 0
    arms = fast.functions["chandelier_arms"]
    assert arms.impl("1").groups_valid == 0 and arms.chosen in ("0", "3")


def test_outputs_are_valid_shapedsl_and_reused(tmp_path):
    seed = tmp_path / "lamp"
    shutil.copytree(LAMP, seed)
    out = tmp_path / "out"
    report, reused = run_validate(str(seed), str(out), progress=False, max_params=200)
    assert not reused and report["summary"]["functions_validated"] >= 4
    assert check_file(str(out / "library.py"), probes=2).errors == 0
    for prog in (out / "programs").glob("*.py"):
        parts = shapedsl.load_program(prog).execute()
        assert parts
    again, reused = run_validate(str(seed), str(out), progress=False, max_params=200)
    assert reused and again["inputs_digest"] == report["inputs_digest"]
    (seed / "implementations" / "segmented_pole" / "1.py").write_text("def broken(:\n")
    third, reused = run_validate(str(seed), str(out), progress=False, max_params=200)
    assert not reused
    assert third["functions"]["segmented_pole"]["implementations"]["1"]["compiled"] is False
    data = json.loads((out / "report.json").read_text())
    assert set(data) >= {"functions", "shapes", "summary"}
    assert set(data["summary"]) >= {"obj", "valid_fn_apps_per_shape", "uncovered_parts_per_shape"}


def test_malformed_seed_directory_names_the_file(tmp_path):
    (tmp_path / "interface.py").write_text("")
    (tmp_path / "shapes").mkdir()
    (tmp_path / "shapes" / "x.json").write_text("{not json")
    with pytest.raises(shapedsl.ShapeDSLError, match="x.json"):
        validate(tmp_path)
