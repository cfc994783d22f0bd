"""Stage (a): the library interface from the design intent, with the toy category's interface as
the in-context example.  The response is compiled and checked by shapedsl (never executed as
Python); its diagnostics go back to the model for at most ``repair_rounds`` rounds."""
from __future__ import annotations

import re

from shapedsl.check import check_source
from shapedsl.diagnostics import Diagnostic, Severity, ShapeDSLError, Span
from shapedsl.library import compile_library
from shapedsl.llm import parse, prompts
from shapedsl.llm.run import Run

_SECTION = re.compile(r"^##\s+([A-Za-z_][A-Za-z0-9_]*)\s*$", re.M)


class StageError(ShapeDSLError):
    """A stage cannot produce what the next one needs (the message says why)."""


def design_functions(design: str) -> list[str]:
    """The function names of a design intent: its ``## name`` sections."""
    return _SECTION.findall(design)


def interface_diagnostics(code: str, filename: str, wanted: list[str]) -> list[Diagnostic]:
    """Everything wrong with a proposed interface: shapedsl check (no probes: bodies are
    stubs), the functions of the design intent, and Valid options entries of at least 2."""
    report = check_source(code, filename, probes=0)
    diags = list(report.diagnostics)
    if report.errors:
        return diags
    lib = compile_library(code, filename)
    have = lib.library_functions
    for name in wanted:
        if name not in have:
            diags.append(Diagnostic("LLM109", Severity.ERROR, Span(filename, 1, 1),
                                    f"the design intent has a function {name}() but the interface does not define it"))
    for name, info in have.items():
        try:
            counts = lib.valid_options(name)
        except ShapeDSLError as exc:
            diags.append(Diagnostic("LLM121", Severity.ERROR, info.span,
                                    f"Valid options of {name}() cannot be evaluated on the defaults: {exc}"))
            continue
        bad = [c for c in counts or () if not isinstance(c, int) or isinstance(c, bool) or c < 2]
        if bad:
            diags.append(Diagnostic("LLM120", Severity.ERROR, info.span,
                                    f"Valid options of {name}() must be part counts of at least 2, got {bad}"))
    return diags


def interface_messages(category: str, design: str) -> list:
    return [prompts.system(), prompts.user(prompts.render(
        "interface.txt", category=category, design=design.strip(),
        toy_interface=prompts.text("toy/interface.py").strip()))]


def run(r: Run, design: str) -> dict:
    path = r.out / "interface.py"
    rec = r.done("interface", "interface")
    if rec and path.is_file():
        return {"skipped": True, "functions": rec["functions"]}
    wanted = design_functions(design)
    messages = interface_messages(r.category, design)
    history = []
    for rnd in range(r.settings.repair_rounds + 1):
        tag = f"interface/round{rnd}"
        reply = r.ask(tag, "interface", messages)
        ex = parse.extract_code(reply.content, tag, reply.finish_reason)
        diags = list(ex.diagnostics)
        code = ""
        if ex.code.strip():
            code = f'"""{r.category.capitalize()} library interface, proposed by {r.models.of("interface")} ' \
                   f'(shapedsl design, stage a)."""\n' + ex.code
            diags += interface_diagnostics(code, "interface.py", wanted)   # the same text in any --out
        errors = [d for d in diags if d.severity is Severity.ERROR]
        history.append({"round": rnd, "diagnostics": [d.header() for d in diags]})
        if code and not errors:
            r.write("interface.py", code)
            names = list(compile_library(code, str(path)).library_functions)
            r.record("interface", "interface", {"functions": names, "rounds": history})
            return {"functions": names, "repair_rounds": rnd}
        messages = messages + [prompts.assistant(reply.content),
                               prompts.user(prompts.render("repair.txt", diagnostics=parse.render(errors)))]
    raise StageError(f"interface: {len(errors)} error(s) left after {r.settings.repair_rounds} repair round(s); "
                     f"first: {errors[0].header()}")
