"""`shapedsl import`: records and hierarchies into a seed directory, through the CLI."""
import json
from pathlib import Path

from click.testing import CliRunner

from shapedsl.cli import main
from shapedsl.seeds.importers import read_shape

DATA = Path(__file__).resolve().parents[1] / "data"


def _record(i, labels):
    return {"id": f"chair_{i}", "partnet_anno_id": i, "category": "chair", "groups": [],
            "parts": [{"label": lab, "coarse_label": lab, "center": [0.0, 0.1 * k, 0.0], "size": [0.4, 0.1, 0.4]}
                      for k, lab in enumerate(labels)]}


def test_import_partnet_by_label(tmp_path):
    records = tmp_path / "labelled.json"
    records.write_text(json.dumps([_record(1, ["leg", "runner"]), _record(2, ["leg", "seat_surface"])]))
    out = tmp_path / "seed"
    res = CliRunner().invoke(main, ["import", "partnet", str(records), "--out", str(out), "--label", "runner"])
    assert res.exit_code == 0, res.output
    files = sorted((out / "shapes").glob("*.json"))
    assert [f.stem for f in files] == ["chair_1"]
    shape = read_shape(files[0])
    assert shape.normalization.scale > 0 and [p.label for p in shape.parts] == ["leg", "runner"]


def test_import_hierarchy_reports_tilt(tmp_path):
    src = DATA / "partnet_hier_example.json"
    res = CliRunner().invoke(main, ["import", "hierarchy", str(src), "--out", str(tmp_path)])
    assert res.exit_code == 0, res.output
    assert "largest dropped tilt" in res.output
    assert len(list((tmp_path / "shapes").glob("*.json"))) == 1


def test_bad_records_name_the_file_and_missing_files_exit_2(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps([_record(1, [])]))
    res = CliRunner().invoke(main, ["import", "partnet", str(bad), "--out", str(tmp_path / "o")])
    assert res.exit_code == 1 and "bad.json" in res.output
    res = CliRunner().invoke(main, ["import", "partnet", str(tmp_path / "missing.json"), "--out", str(tmp_path)])
    assert res.exit_code == 2
