"""shapedsl sampler-report, the coverage measure, the TOML config and endpoint failures at the CLI."""
import dataclasses
import json
from collections import Counter
from pathlib import Path

import pytest
from click.testing import CliRunner

from shapedsl.cli import main
from shapedsl.llm import commands, coverage
from shapedsl.llm.client import ClientConfig
from shapedsl.llm.options import DESIGN
from shapedsl.llm.run import Models, Settings

ROOT = Path(__file__).resolve().parents[2]
CHAIR = ROOT / "examples" / "chair"
SAMPLER = ROOT / "shapedsl" / "llm" / "authored" / "chair" / "sampler_1.py"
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


def test_compose_moves_the_imports_the_language_accepts_and_drops_library_ones():
    sam = ("from library import *\nfrom math import sqrt\nimport math as m\n\n\n"
           "def sample_shape():\n    return sqrt(m.pi)\n")
    src = coverage.compose("def seat(x: float) -> float:\n    return x\n", sam)
    assert src.startswith("from math import sqrt\nimport math as m\n") and "from library" not in src
    assert src.count("import") == 2 and "def sample_shape" in src and "def seat" in src


def test_sampler_report_json():
    res = CliRunner().invoke(main, ["sampler-report", str(CHAIR / "library.py"),
                                    str(SAMPLER),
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
                                     str(SAMPLER), "--samples", "3"]).output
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


# ---------------------------------------------------------------- precedence: flag > --config > default
@pytest.fixture
def design_run(tmp_path, monkeypatch):
    """Runs ``shapedsl design`` up to the pipeline and returns the Run it would have run."""
    seen = {}

    def fake_run_design(r, *args, **kwargs):
        seen["run"] = r
        return {"calls": 0, "replayed": 0, "retries": 0, "prompt_tokens": 0, "completion_tokens": 0,
                "seconds_total": 0.0}
    monkeypatch.setattr(commands, "run_design", fake_run_design)
    monkeypatch.delenv("SHAPEDSL_MODEL", raising=False)
    (tmp_path / "design.md").write_text("# Chair\n\n## legs\nThe legs of a chair.\n")

    def invoke(*args, config=None, env=None):
        extra = []
        if config is not None:
            (tmp_path / "c.toml").write_text(config)
            extra = ["--config", str(tmp_path / "c.toml")]
        res = CliRunner().invoke(main, ["design", "--intent", str(tmp_path / "design.md"), "--out",
                                        str(tmp_path / "out"), "--stages", "interface", *extra, *args], env=env)
        return res, seen.pop("run", None)
    return invoke


FILE = ('[models]\ndefault = "from-file"\n[client]\ntimeout = 9\nconcurrency = 2\nmax_calls = 7\n'
        '[pipeline]\nk_apps = 3\nk_impls = 2\nrepair_rounds = 0\ntemperature = 0.1\n')


def test_an_explicit_flag_beats_the_config_file_even_at_its_default_value(design_run):
    res, r = design_run("--model", "flag", "--k-apps", "5", "--timeout", "120", "--max-calls", "3", config=FILE)
    assert res.exit_code == 0, res.output
    assert r.models.default == "flag" and r.settings.k_apps == 5 and r.client.config.timeout == 120.0
    assert r.client.config.max_calls == 3
    assert r.settings.k_impls == 2 and r.client.config.concurrency == 2 and r.settings.temperature == 0.1


def test_the_config_file_beats_the_default(design_run):
    res, r = design_run(config=FILE, env={"SHAPEDSL_MODEL": "from-env"})
    assert res.exit_code == 0, res.output
    assert r.models.default == "from-file" and r.settings.k_apps == 3 and r.settings.repair_rounds == 0
    assert r.client.config.timeout == 9.0 and r.client.config.max_calls == 7


def test_the_default_applies_when_neither_is_given(design_run):
    res, r = design_run(env={"SHAPEDSL_MODEL": "from-env"})
    assert res.exit_code == 0, res.output
    assert r.models == Models(default="from-env") and r.settings == Settings()
    assert r.client.config == ClientConfig()


def test_pipeline_k_apps_in_the_config_is_one_value_checked_as_the_option_is(design_run):
    res, r = design_run("--model", "m", config="[pipeline]\nk_apps = 7\n")
    assert res.exit_code == 0 and "multiple values" not in res.output and r.settings.k_apps == 7
    res, r = design_run("--model", "m", config="[pipeline]\nk_apps = 0\n")
    assert res.exit_code == 2 and "[pipeline] k_apps: 0 is not in the range 1<=x<=50" in res.output and r is None
    res, r = design_run("--model", "m", config="[pipeline]\nk_aps = 7\n")
    assert res.exit_code == 2 and "k_aps" in res.output and r is None


def test_every_option_named_like_a_setting_takes_its_default_from_the_one_table():
    tables = {f.name for cls in DESIGN.tables.values() for f in dataclasses.fields(cls)}
    for param in commands.design.params:
        if param.name in DESIGN.options:
            assert param.default == DESIGN.default(param.name), param.name
        else:
            assert param.name not in tables, f"--{param.name} sets a setting outside options.DESIGN"


def test_repair_rounds_from_the_file_and_from_the_flag_reach_the_stage(tmp_path, server):
    server.answer = "```python\ndef legs(CF: CoordFrame) -> List[Part]:\n    return [\n```"
    (tmp_path / "c.toml").write_text("[pipeline]\nrepair_rounds = 0\n")
    res = CliRunner().invoke(main, _design_args(tmp_path, server, "--model", "m", "--config", str(tmp_path / "c.toml")),
                             env={"OPENAI_API_KEY": "k"})
    assert res.exit_code == 1 and len(server.requests) == 1
    res = CliRunner().invoke(main, _design_args(tmp_path, server, "--model", "m", "--config", str(tmp_path / "c.toml"),
                                                "--repair-rounds", "1"), env={"OPENAI_API_KEY": "k"})
    assert res.exit_code == 1 and "after 1 repair round" in res.output and len(server.requests) == 3
