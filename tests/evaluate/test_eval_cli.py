"""`shapedsl eval` on the command line: a seed directory validated on the way, exit codes and
messages for bad inputs (never a traceback)."""
import json

import pytest
from click.testing import CliRunner

from shapedsl.cli import main


def invoke(*args):
    return CliRunner().invoke(main, [str(a) for a in args])


def test_help_lists_the_options():
    r = invoke("eval", "--help")
    assert r.exit_code == 0
    for opt in ("--model", "--shapes", "--category", "--limit", "--time-budget", "--out", "--baseline"):
        assert opt in r.output


def test_seed_directory_is_validated_then_evaluated(mini_seed, heldout, tmp_path):
    out = tmp_path / "ev"
    r = invoke("eval", mini_seed, "--shapes", heldout, "--baseline", "make-part", "--out", out, "--limit", 2,
               "--points", 1000, "--sheet-rows", 1)
    assert r.exit_code == 0, r.output
    assert "| make-part baseline | chair | 2 |" in r.output
    validation = json.loads((out / "validate" / "report.json").read_text())
    report = json.loads((out / "report.json").read_text())
    assert report["validated_functions"] == [n for n, f in validation["functions"].items() if f["validated"]]
    assert report["excluded_seed_shapes"] == 1          # chair_182 is a seed of the mini library
    assert report["shapes"] == 2 and report["limit"] == 2
    # the same command again resumes (nothing left to do) and exits 0
    again = invoke("eval", mini_seed, "--shapes", heldout, "--baseline", "make-part", "--out", out, "--limit", 2,
                   "--points", 1000, "--sheet-rows", 1)
    assert again.exit_code == 0 and "resuming: 2 results" in again.output


@pytest.mark.parametrize("args, code, message", [
    (["no/such/dir", "--shapes", "{held}", "--baseline", "make-part"], 2, "no such directory"),
    (["{lib}", "--shapes", "no/such.json", "--baseline", "make-part"], 2, "no such file or folder"),
    (["{lib}", "--shapes", "{held}"], 2, "nothing to evaluate"),
    (["{lib}", "--shapes", "{held}", "--baseline", "llm"], 2, "Invalid value for '--baseline'"),
    (["{lib}", "--shapes", "{held}", "--baseline", "make-part", "--limit", "0"], 2, "Invalid value for '--limit'"),
    (["{lib}", "--shapes", "{held}", "--baseline", "make-part", "--time-budget", "0"], 2, "--time-budget"),
    (["{lib}", "--baseline", "make-part"], 2, "Missing option '--shapes'"),
    (["{lib}", "--shapes", "{held}", "--model", "{junk}"], 2, "model"),
    (["{lib}", "--shapes", "{bad}", "--baseline", "make-part"], 1, "bad.jsonl:2"),
])
def test_bad_inputs_exit_with_a_message(validated, heldout, tmp_path, args, code, message):
    bad = tmp_path / "bad.jsonl"
    bad.write_text(heldout.read_text().splitlines()[0] + "\n{not json\n")
    junk = tmp_path / "junk.pt"
    junk.write_bytes(b"not a checkpoint")
    subst = {"{lib}": validated, "{held}": heldout, "{bad}": bad, "{junk}": junk}
    r = invoke("eval", *[subst.get(a, a) for a in args], "--out", tmp_path / "ev")
    assert r.exit_code == code, r.output
    assert message in r.output
    assert "Traceback" not in r.output
