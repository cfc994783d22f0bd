"""The LLM-only baseline (the paper's comparison): after the interface, K_I implementations per
function from the descriptions alone: no seed shapes, no examples, no validation.  Proposals
are checked and repaired like stage (c); ``baseline/library.py`` takes, per function, the first
proposal that checks clean (else the first one)."""
from __future__ import annotations

from shapedsl.library import load_library
from shapedsl.llm import prompts
from shapedsl.llm.implementations import function_source, propose
from shapedsl.llm.run import Run


def baseline_messages(category: str, interface_text: str, name: str) -> list:
    return [prompts.system(), prompts.user(prompts.render("baseline.txt", category=category,
                                                           interface=interface_text.strip(), function=name))]


def run(r: Run) -> dict:
    interface_path = r.out / "interface.py"
    interface = load_library(interface_path)
    interface_text = interface_path.read_text(encoding="utf-8")
    names = list(interface.library_functions)
    items = [(f, k) for f in range(len(names)) for k in range(r.settings.k_impls)]

    def one(item) -> dict:
        f, k = item
        name = names[f]
        rec = r.done("baseline", f"{name}.{k}")
        if rec:
            return rec
        rel = f"baseline/implementations/{name}/{k}.py"
        code, _, history = propose(r, name, k, baseline_messages(r.category, interface_text, name),
                                   frozenset(names) - {name}, rel, stage="baseline")
        if code:
            r.write(rel, code)
        rec = {"function": name, "k": k, "rounds": history, "clean": bool(code) and history[-1]["errors"] == 0,
               "written": bool(code)}
        r.record("baseline", f"{name}.{k}", rec)
        return rec

    recs = r.map(one, items, "baseline")
    chosen = {}
    for rec in recs:
        if rec["written"] and (rec["function"] not in chosen or (rec["clean"] and not chosen[rec["function"]][1])):
            chosen[rec["function"]] = (rec["k"], rec["clean"])
    parts = [f'"""LLM-only baseline library (shapedsl design --baseline): no seed shapes, no validation."""\n'
             "from typing import List\nimport math\nimport random\n"]
    for name in names:
        if name in chosen:
            src = (r.out / f"baseline/implementations/{name}/{chosen[name][0]}.py").read_text(encoding="utf-8")
            body = "\n".join(ln for ln in src.splitlines() if not ln.startswith(("from typing", "import math", "import random")))
            parts.append(body.strip())
        else:
            parts.append(function_source(interface_text, name))
    r.write("baseline/library.py", "\n\n\n".join(parts) + "\n")
    return {"proposals": sum(x["written"] for x in recs), "clean": sum(x["clean"] for x in recs),
            "functions": len(chosen)}
