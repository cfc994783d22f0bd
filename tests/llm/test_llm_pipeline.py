"""The whole pipeline with the real openai client: a small chair run recorded from the local
server (llm/authoring.py's Author plays the model), then replayed offline: a complete seed
directory, byte-identical replays, resumption after an interrupted run, clean failures."""
import hashlib
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

from shapedsl.llm.authoring import MODELS, Author
from shapedsl.llm.cassette import Cassette
from shapedsl.llm.client import ClientConfig, LLMClient, LLMError
from shapedsl.llm.pipeline import run_design
from shapedsl.llm.run import STAGES, Models, Run, Settings

ROOT = Path(__file__).resolve().parents[2]
SHAPES = ("chair_182", "chair_2503", "chair_3280", "chair_36881")
FAST = dict(k_apps=2, k_impls=1, sampler_samples=40, repair_rounds=1, sampler_rounds=1,
            validate={"max_params": 400, "fast": False})


def tree(root: Path) -> dict:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def example(tmp_path_factory):
    """A four-shape copy of examples/chair (named chair, so the authored samplers apply)."""
    src, dst = ROOT / "examples" / "chair", tmp_path_factory.mktemp("ex") / "chair"
    for name in ("design.md", "interface.py", "library.py"):
        (dst).mkdir(exist_ok=True)
        shutil.copy(src / name, dst / name)
    shutil.copytree(src / "implementations", dst / "implementations")
    for sid in SHAPES:
        (dst / "shapes").mkdir(exist_ok=True)
        shutil.copy(src / "shapes" / f"{sid}.json", dst / "shapes" / f"{sid}.json")
        shutil.copytree(src / "applications" / sid, dst / "applications" / sid)
    return dst


def client_for(cassette, **kw):
    return LLMClient(ClientConfig(**kw), cassette)


def design(out, cassette, example, **client_kw):
    r = Run(out, client_for(cassette, **client_kw), Models(**MODELS), Settings(**FAST))
    return run_design(r, example / "design.md", example / "shapes", STAGES, echo=lambda s: None), r


@pytest.fixture(scope="module")
def recorded(example, tmp_path_factory, module_server):
    """One run recorded through the real SDK against the local server."""
    base = tmp_path_factory.mktemp("rec")
    module_server.responder = Author(example, base / "out")
    summary, _ = design(base / "out", Cassette(base / "cas", "record"), example,
                        base_url=module_server.base_url, api_key="k", concurrency=2)
    return base, summary, len(module_server.requests), list(module_server.requests)


def module_requests(recorded):
    return recorded[3]


def test_recorded_run_is_a_complete_seed_directory(recorded):
    base, summary, requests, _ = recorded
    out = base / "out"
    assert requests == summary["calls"] > 0 and summary["replayed"] == 0
    for rel in ("design.md", "README.md", "interface.py", "validated/library.py", "validated/report.json",
                "validated/samplers/sampler_0.py", "validated/samplers/sampler_1.py",
                "validated/samplers/sampler_0.coverage.json", "pipeline/summary.json"):
        assert (out / rel).is_file(), rel
    assert len(list((out / "shapes").glob("*.json"))) == len(SHAPES)
    assert list((out / "validated" / "programs").glob("*.py"))
    assert summary["functions_validated"] >= 1 and summary["prompt_tokens"] > 0
    assert set(summary["calls_by_stage"]) == {"describe", "interface", "applications", "implementations", "sampler"}
    # the shapes got their VLM descriptions; the first interface answer was repaired
    assert summary["stages"]["interface"]["repair_rounds"] == 1
    assert not list(out.rglob("*.tmp*"))
    images = [part["image_url"]["url"] for body in module_requests(recorded) for m in body["messages"]
              if isinstance(m["content"], list) for part in m["content"] if part["type"] == "image_url"]
    assert len(images) == len(SHAPES) and all(u.startswith("data:image/png;base64,") for u in images)
    from shapedsl.validate.seeddir import load_seed_dir
    assert set(load_seed_dir(out).shapes) == set(SHAPES)


def comparable(root: Path) -> dict:
    """The tree without validate's report (its timings vary; everything else is the same bytes)."""
    t = tree(root)
    t.pop("validated/report.json", None)
    return t


@pytest.fixture(scope="module")
def replayed(recorded, example, tmp_path_factory):
    """Two replays into the same --out (validate writes the seed path into its outputs)."""
    base, summary, _, _ = recorded

    def no_network(*a, **k):
        raise AssertionError("replay touched the network")
    out, trees = tmp_path_factory.mktemp("replay") / "out", []
    for _ in range(2):
        shutil.rmtree(out, ignore_errors=True)
        r = Run(out, LLMClient(ClientConfig(), Cassette(base / "cas", "replay"), transport=no_network),
                Models(**MODELS), Settings(**FAST))
        s = run_design(r, example / "design.md", example / "shapes", STAGES, echo=lambda s: None)
        assert s["replayed"] == s["calls"] == summary["calls"]
        trees.append(comparable(out))
    return out, trees


def test_replay_is_offline_and_byte_identical(recorded, replayed):
    out, (first, second) = replayed
    assert first == second
    assert set(first) == set(tree(recorded[0] / "out")) - {"validated/report.json"}


def test_interrupted_run_resumes_where_it_stopped(recorded, replayed, example):
    base, summary, _, _ = recorded
    out, (want, _) = replayed
    shutil.rmtree(out)
    with pytest.raises(LLMError, match="budget spent"):
        design(out, Cassette(base / "cas", "replay"), example, max_calls=summary["calls"] // 2)
    assert not list(out.rglob("*.tmp"))
    again, _ = design(out, Cassette(base / "cas", "replay"), example)
    assert again["calls"] == summary["calls"] - summary["calls"] // 2       # the finished steps are skipped
    got = comparable(out)
    got.pop("pipeline/summary.json"), want.pop("pipeline/summary.json")      # the resumed run counts fewer calls
    assert got == want


def test_killed_process_resumes(recorded, replayed, example):
    """SIGKILL in the middle of the applications stage, then the same command again."""
    base, summary, _, _ = recorded
    out, (want, _) = replayed
    shutil.rmtree(out)
    cmd = [sys.executable, "-m", "shapedsl.cli", "design", "--intent", str(example / "design.md"),
           "--shapes", str(example / "shapes"), "--out", str(out), "--replay", str(base / "cas"),
           "--model", MODELS["default"], "--model-apps-extra", MODELS["apps_extra"], "--vlm-model", MODELS["describe"],
           "--stages", "describe,interface,applications", "--k-apps", "2", "--repair-rounds", "1", "--concurrency", "1"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=ROOT)
    marker = out / "pipeline" / "applications"
    while proc.poll() is None and not (marker.is_dir() and any(marker.iterdir())):
        time.sleep(0.001)
    proc.kill()
    proc.wait()
    done = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    got = tree(out)
    assert not [p for p in got if p.endswith(".tmp")]
    assert got.pop("pipeline/summary.json") != want.get("pipeline/summary.json")    # another set of stages
    assert got == {k: v for k, v in want.items() if k in got}
    assert {k for k in got if k.startswith("applications/")} == {k for k in want if k.startswith("applications/")
                                                                 and int(Path(k).stem) < 1000}


def test_cli_failures_are_clear(recorded, example, tmp_path):
    from shapedsl.cli import main
    base, _, _, _ = recorded
    args = ["design", "--intent", str(example / "design.md"), "--shapes", str(example / "shapes"),
            "--out", str(tmp_path / "o")]
    res = CliRunner().invoke(main, args + ["--replay", str(base / "cas"), "--model", "other-model"])
    assert res.exit_code == 1 and "is not in the cassette" in res.output and "Traceback" not in res.output
    res = CliRunner().invoke(main, args + ["--replay", str(base / "cas"), "--record", str(tmp_path / "c")])
    assert res.exit_code == 2 and "exclude each other" in res.output
    res = CliRunner().invoke(main, args + ["--stages", "interface,nope", "--model", "m"])
    assert res.exit_code == 2 and "unknown stage" in res.output
    res = CliRunner().invoke(main, args + ["--model", "m", "--base-url", "http://127.0.0.1:9/v1",
                                           "--retries", "0", "--stages", "interface"],
                             env={"OPENAI_API_KEY": "k"})
    assert res.exit_code == 1 and "cannot connect" in res.output and "Traceback" not in res.output
    assert not (tmp_path / "o" / "interface.py").exists()


def test_baseline_mode(recorded, example, module_server, tmp_path):
    """The LLM-only baseline: the interface, then implementations from the descriptions alone."""
    out = tmp_path / "b"
    module_server.responder = Author(example, out)
    r = Run(out, client_for(None, base_url=module_server.base_url, api_key="k"), Models(**MODELS), Settings(**FAST))
    s = run_design(r, example / "design.md", None, ("interface", "baseline"), echo=lambda s: None)
    assert s["stages"]["baseline"]["functions"] == len(s["stages"]["interface"]["functions"])
    assert not (out / "validated").exists() and not (out / "applications").exists()
    from shapedsl.library import load_library
    lib = load_library(out / "baseline" / "library.py")
    assert set(lib.library_functions) == set(s["stages"]["interface"]["functions"])
    sent = [m for body in module_server.requests[-s["calls"]:] for m in body["messages"]]
    assert not any("Example 1:" in str(m["content"]) for m in sent)       # no seed shapes shown
