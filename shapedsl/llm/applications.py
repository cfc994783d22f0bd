"""Stage (b): K_A application programs per seed shape.  The shape goes to the model as its
labelled part list and its description; the first sample comes from the ``apps_first`` model
and the others from ``apps_extra`` (the paper's split).  Each answer is parsed, compiled and
its ``group_parts`` calls extracted with shapedsl's own triplet extraction; calls whose group
size is not among the function's Valid options are pruned and recorded, and an application
with no valid call left (or that does not compile) goes to ``rejected/`` with the reason."""
from __future__ import annotations

import dataclasses
import os

from shapedsl.diagnostics import ShapeDSLError
from shapedsl.library import load_library
from shapedsl.llm import parse, prompts
from shapedsl.llm.run import Run
from shapedsl.llm.shapes import part_list
from shapedsl.validate.applications import extract
from shapedsl.validate.seeddir import load_seed_dir

HEADER = "from interface import *\n\n\n"


def application_messages(category: str, interface_text: str, shape) -> list:
    return [prompts.system(), prompts.user(prompts.render(
        "applications.txt", category=category, interface=interface_text.strip(),
        toy_application=prompts.text("toy/application.py").strip(),
        description=shape.shape.description.strip() or f"a {category}", parts=part_list(shape.shape)))]


def judge(seed, sid: str, path, interface) -> dict:
    """Triplets kept and pruned for one application file (shapedsl's extraction)."""
    one = dataclasses.replace(seed, applications={sid: [path]})
    ex = extract(one, interface)
    return {"triplets": [{"function": t.function, "group": list(t.group)} for t in ex.triplets],
            "pruned": [{"function": t.function, "group": list(t.group), "why": why} for t, why in ex.dropped],
            "notes": [n.replace(str(path), path.name) for n in ex.notes]}


def run(r: Run) -> dict:
    seed = load_seed_dir(r.out)
    interface = load_library(seed.interface_path)
    interface_text = seed.interface_path.read_text(encoding="utf-8")
    forbid = frozenset(interface.library_functions)
    items = [(sid, k) for sid in sorted(seed.shapes) for k in range(r.settings.k_apps)]

    def one(item) -> dict:
        sid, k = item
        rec = r.done("applications", f"{sid}.{k}")
        if rec:
            return rec
        tag = f"applications/{sid}/{k}"
        reply = r.ask(tag, "apps_first" if k == 0 else "apps_extra",
                      application_messages(r.category, interface_text, seed.shapes[sid]), sample=k)
        with r.work:
            ex = parse.extract_code(reply.content, tag, reply.finish_reason, want={"program"}, forbid=forbid)
            rec = {"shape": sid, "k": k, "diagnostics": [d.header() for d in ex.diagnostics]}
            path = r.out / "applications" / sid / f"{k}.py"
            rejected = r.out / "rejected" / "applications" / sid / f"{k}.py"
            if not ex.ok:
                rec.update(status="rejected", why="no usable program() in the response")
                if ex.code.strip():
                    r.write(str(rejected.relative_to(r.out)), HEADER + ex.code)
            else:
                r.write(str(path.relative_to(r.out)), HEADER + ex.code)
                try:
                    rec.update(judge(seed, sid, path, interface))
                except ShapeDSLError as exc:
                    rec.update(triplets=[], pruned=[], notes=[f"does not compile: {exc}"])
                if rec["triplets"]:
                    rec["status"] = "kept"
                    if rejected.exists():
                        os.unlink(rejected)
                else:
                    reasons = [p["why"] for p in rec["pruned"]] + rec["notes"]
                    rec.update(status="rejected", why="no valid function application: " +
                               ("; ".join(reasons)[:500] if reasons else "the program calls no library function"))
                    rejected.parent.mkdir(parents=True, exist_ok=True)
                    os.replace(path, rejected)
            r.record("applications", f"{sid}.{k}", rec)
            return rec

    recs = r.map(one, items, "applications")
    return {"applications": len(recs), "kept": sum(x["status"] == "kept" for x in recs),
            "rejected": sum(x["status"] == "rejected" for x in recs),
            "calls_pruned": sum(len(x.get("pruned", [])) for x in recs),
            "triplets": sum(len(x.get("triplets", [])) for x in recs)}
