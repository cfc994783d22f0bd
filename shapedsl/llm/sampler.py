"""The sampler stage: ``sample_shape(G_CF)`` from the validated library and seed programs, then
``sampler_rounds`` rounds of automatic feedback from the coverage report.  Every version is
kept (``validated/samplers/sampler_<k>.py``, the library with the sampler appended, and its
report ``sampler_<k>.coverage.json``), for the recognition networks' mixture."""
from __future__ import annotations

import json
from pathlib import Path

from shapedsl.diagnostics import ShapeDSLError
from shapedsl.library import compile_library
from shapedsl.llm import coverage, parse, prompts
from shapedsl.llm.implementations import function_source
from shapedsl.llm.run import Run

MAX_PROGRAMS = 6


def library_interface(library_source: str, names: list[str]) -> str:
    """Signatures and doc-strings of the library's functions (bodies elided)."""
    out = []
    for name in names:
        src = function_source(library_source, name)
        lines = src.splitlines()
        # keep the def line(s) and the doc-string, then `...`
        end, quotes = 0, 0
        for i, ln in enumerate(lines):
            quotes += ln.count('"""')
            if quotes >= 2:
                end = i
                break
        out.append("\n".join(lines[:end + 1] + ["    ..."]))
    return "\n\n\n".join(out)


def seed_program_texts(validated: Path) -> dict[str, str]:
    return {p.stem: p.read_text(encoding="utf-8") for p in sorted((validated / "programs").glob("*.py"))}


def _shown_programs(programs: dict[str, str]) -> str:
    ids = sorted(programs)
    if len(ids) > MAX_PROGRAMS:
        ids = [ids[round(j * (len(ids) - 1) / (MAX_PROGRAMS - 1))] for j in range(MAX_PROGRAMS)]
    return "\n\n".join(f"# {sid}\n" + "\n".join(ln for ln in programs[sid].splitlines()
                                                  if not ln.startswith(("from ", '"""', "import "))).strip()
                       for sid in ids)


def evaluate(library_source: str, sampler_code: str, filename: str, seeds, n: int) -> tuple[str, dict]:
    """The composed sampler library and its coverage report (a report with ``error`` when it
    does not compile or has no sample_shape)."""
    source = coverage.compose(library_source, sampler_code)
    try:
        lib = compile_library(source, filename)
    except ShapeDSLError as exc:
        return source, {"samples": 0, "requested": n, "error": f"does not compile: {exc}", "functions": {},
                        "unused": []}
    if "sample_shape" not in lib.functions:
        return source, {"samples": 0, "requested": n, "error": "no sample_shape() defined", "functions": {},
                        "unused": []}
    return source, coverage.coverage(lib, n, seeds=seeds)


def run(r: Run) -> dict:
    validated = r.out / "validated"
    library_source = (validated / "library.py").read_text(encoding="utf-8")
    lib = compile_library(library_source, str(validated / "library.py"))
    names = list(lib.library_functions)
    if not names:
        return {"samplers": 0, "note": "no validated function: no sampler"}
    programs = seed_program_texts(validated)
    seeds = coverage.seed_structures(library_source, programs)
    messages = [prompts.system(), prompts.user(prompts.render(
        "sampler.txt", category=r.category, interface=library_interface(library_source, names),
        programs=_shown_programs(programs), toy_sampler=prompts.text("toy/sampler.py").strip()))]
    versions = []
    n = r.settings.sampler_samples
    for rnd in range(r.settings.sampler_rounds + 1):
        tag = f"sampler/round{rnd}"
        rel = f"validated/samplers/sampler_{rnd}.py"
        rec = r.done("sampler", f"round{rnd}")
        if rec:
            reply_text, report = rec["response"], rec["report"]
        else:
            reply = r.ask(tag, "sampler", messages)
            reply_text = reply.content
            ex = parse.extract_code(reply.content, tag, reply.finish_reason, want={"sample_shape"},
                                    forbid=frozenset(names))
            source, report = evaluate(library_source, ex.code, rel, seeds, n)    # relative, as in the feedback
            report["diagnostics"] = [d.header() for d in ex.diagnostics]
            r.write(rel, source)
            r.write(rel.replace(".py", ".coverage.json"), json.dumps(report, indent=1, sort_keys=True) + "\n")
            r.record("sampler", f"round{rnd}", {"response": reply.content, "report": report})
        versions.append({"file": rel, "samples": report["samples"], "error": report["error"],
                         "unused": report["unused"], "distance": report.get("distance")})
        text = coverage.render(report)
        if report.get("diagnostics"):
            text += "\nparsing your answer: " + "; ".join(report["diagnostics"])
        messages = messages + [prompts.assistant(reply_text), prompts.user(prompts.render(
            "sampler_feedback.txt", n=str(n), report=text))]
    return {"samplers": len(versions), "versions": versions}
