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


def _records(tmp_path, *records):
    path = tmp_path / "labelled.json"
    path.write_text(json.dumps(list(records)))
    return path


def _imported(out):
    return sorted(f.stem for f in (out / "shapes").glob("*.json"))


def test_ids_take_a_comma_list_a_file_and_repeat(tmp_path):
    records = _records(tmp_path, *(_record(i, ["leg", "seat"]) for i in range(1, 6)))
    ids = tmp_path / "ids.txt"
    ids.write_text("chair_4  # a comment\n\nchair_5\n")
    out = tmp_path / "seed"
    res = CliRunner().invoke(main, ["import", "partnet", str(records), "--out", str(out),
                                    "--ids", "chair_2, chair_1", "--ids", f"@{ids}", "--id", "chair_3"])
    assert res.exit_code == 0, res.output
    assert _imported(out) == ["chair_1", "chair_2", "chair_3", "chair_4", "chair_5"]
    res = CliRunner().invoke(main, ["import", "partnet", str(records), "--out", str(out), "--ids", "chair_9"])
    assert res.exit_code == 1 and "chair_9" in res.output and "no such record" in res.output
    res = CliRunner().invoke(main, ["import", "partnet", str(records), "--out", str(out), "--ids", "@nowhere.txt"])
    assert res.exit_code == 2 and "nowhere.txt" in res.output


def test_max_parts_skips_large_records_counts_them_and_exits_1(tmp_path):
    records = _records(tmp_path, _record(1, ["leg"] * 3), _record(2, ["leg"] * 8), _record(3, ["leg"] * 2),
                       _record(4, ["leg"] * 9))
    out = tmp_path / "seed"
    res = CliRunner().invoke(main, ["import", "partnet", str(records), "--out", str(out),
                                                    "--max-parts", "5"])
    assert res.exit_code == 1, res.output
    assert _imported(out) == ["chair_1", "chair_3"]
    assert "imported 2 shape(s)" in res.stdout
    assert "skipped 2 record(s) with more than --max-parts=5 parts: chair_2 (8), chair_4 (9)" in res.stderr


def test_unknown_category_or_label_is_a_usage_error_listing_what_exists(tmp_path):
    records = _records(tmp_path, _record(1, ["leg", "runner"]), _record(2, ["leg", "seat_surface"]))
    out = tmp_path / "seed"
    res = CliRunner().invoke(main, ["import", "partnet", str(records), "--out", str(out), "--category", "chiar"])
    assert res.exit_code == 2 and "'chiar'" in res.output and "it has: chair" in res.output
    res = CliRunner().invoke(main, ["import", "partnet", str(records), "--out", str(out), "--label", "legs"])
    assert res.exit_code == 2 and "'legs'" in res.output and "leg, runner, seat_surface" in res.output
    assert not out.exists()
    # a known label that no selected shape has is not an error: nothing to import, exit 0
    res = CliRunner().invoke(main, ["import", "partnet", str(records), "--out", str(out),
                                    "--label", "runner", "--label", "seat_surface"])
    assert res.exit_code == 0 and "imported 0" in res.output
