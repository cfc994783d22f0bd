"""shapedsl sampler-report, the coverage measure, the TOML config and endpoint failures at the CLI."""
import json
from collections import Counter
from pathlib import Path

from click.testing import CliRunner

from shapedsl.cli import main
from shapedsl.llm import coverage

ROOT = Path(__file__).resolve().parents[2]
CHAIR = ROOT / "examples" / "chair"
INTERFACE = '''from typing import List


def legs(CF: CoordFrame, n: int = 4) -> List[Part]:
    """
    Description: legs.
    Parts:
        legs: the legs.
        Valid options: [n]
    Parameters:
        n (int): how many legs, in [2, 4].
    """
    ...
'''


def test_jaccard_of_structures():
    a, b = Counter({("f", 1): 2, ("g",): 1}), Counter({("f", 1): 1, ("h",): 1})
    assert coverage.jaccard(a, a) == 0.0 and coverage.jaccard(a, Counter()) == 1.0
    assert coverage.jaccard(a, b) == 1 - 1 / 4


def test_sampler_report_json():
    res = CliRunner().invoke(main, ["sampler-report", str(CHAIR / "library.py"),
                                    str(ROOT / "shapedsl" / "llm" / "authored" / "chair" / "sampler_1.py"),
                                    "--samples", "12", "--json"])
    assert res.exit_code == 0, res.output
    rep = json.loads(res.output)
    assert rep["samples"] == 12 and rep["error"] is None
    assert set(rep["functions"]) >= {"seat", "four_leg_base"}
    seat = rep["functions"]["seat"]
    assert seat["calls"] == 12 and set(seat["part_counts"]) <= set(seat["achievable_part_counts"])
    d = rep["distance"]
    assert d["seed_programs"] == len(list((CHAIR / "programs").glob("*.py")))
    assert 0 <= d["seed_to_sample"] <= 1 and "Jaccard" in d["measure"]
    text = CliRunner().invoke(main, ["sampler-report", str(CHAIR / "library.py"),
                                     str(ROOT / "shapedsl" / "llm" / "authored" / "chair" / "sampler_1.py"), "--samples", "3"]).output
    assert "structure distance to the" in text and "seat: 3 calls" in text


def test_sampler_report_without_sample_shape(tmp_path):
    (tmp_path / "s.py").write_text("def helper(x: float) -> float:\n    return x\n")
    res = CliRunner().invoke(main, ["sampler-report", str(CHAIR / "library.py"), str(tmp_path / "s.py")])
    assert res.exit_code == 1 and "no sample_shape()" in res.output and "Traceback" not in res.output


def _design_args(tmp_path, server, *extra):
    (tmp_path / "design.md").write_text("# Chair\n\n## legs\nThe legs of a chair.\n")
    return ["design", "--intent", str(tmp_path / "design.md"), "--out", str(tmp_path / "out"),
            "--base-url", server.base_url, "--stages", "interface", "--retries", "1", *extra]


def test_config_file_names_the_models(tmp_path, server):
    server.answer = "Here you go:\n```python\n" + INTERFACE + "```"
    (tmp_path / "c.toml").write_text('[models]\ndefault = "small"\ninterface = "reasoning"\n'
                                     '[client]\nconcurrency = 2\n[pipeline]\ntemperature = 0.2\n')
    res = CliRunner().invoke(main, _design_args(tmp_path, server, "--config", str(tmp_path / "c.toml")),
                             env={"OPENAI_API_KEY": "k"})
    assert res.exit_code == 0, res.output
    sent = server.requests[0]
    assert sent["model"] == "reasoning" and sent["temperature"] == 0.2
    assert "def legs" in (tmp_path / "out" / "interface.py").read_text()
    (tmp_path / "bad.toml").write_text("[modles]\ndefault = 'x'\n")
    res = CliRunner().invoke(main, _design_args(tmp_path, server, "--config", str(tmp_path / "bad.toml")))
    assert res.exit_code == 2 and "unknown table(s) modles" in res.output


def test_garbage_answers_fail_cleanly(tmp_path, server):
    server.faults = ["garbage"] * 4
    res = CliRunner().invoke(main, _design_args(tmp_path, server, "--model", "m"), env={"OPENAI_API_KEY": "k"})
    assert res.exit_code == 1 and "malformed response body" in res.output and "Traceback" not in res.output
    assert not (tmp_path / "out" / "interface.py").exists() and not list((tmp_path / "out").rglob("*.tmp"))


def test_an_answer_that_never_checks_fails_after_the_repair_rounds(tmp_path, server):
    server.answer = "```python\ndef legs(CF: CoordFrame) -> List[Part]:\n    return [\n```"
    res = CliRunner().invoke(main, _design_args(tmp_path, server, "--model", "m", "--repair-rounds", "1"),
                             env={"OPENAI_API_KEY": "k"})
    assert res.exit_code == 1 and "after 1 repair round" in res.output and "Traceback" not in res.output
    assert len(server.requests) == 2 and not (tmp_path / "out" / "interface.py").exists()
