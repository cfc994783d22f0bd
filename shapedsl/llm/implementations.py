"""Stage (c): K_I implementation proposals per interface function.

The prompt shows at most ``max_examples`` input-output examples, drawn evenly over the seed
shapes that have a valid application of the function: the group's frame, the call with every
parameter masked as ``?``, and the group's parts.  It gives the paper's hints (no no-op
parameter; parts connected and standing on the ground) and asks for the re-parameterisation:
the parameter values the proposal needs for each example.  Those answers become extra
application programs (``applications/<shape>/<1000 * (f + 1) + 10 * k + e>.py``), so
validation sees them as triplets.  Each proposal is checked by ``shapedsl check`` and its
diagnostics go back to the model for at most ``repair_rounds`` rounds; the last version is
kept either way (validation decides)."""
from __future__ import annotations

from pathlib import Path

from shapedsl.check import check_source
from shapedsl.diagnostics import Severity
from shapedsl.ir import T
from shapedsl.library import Library, load_library
from shapedsl.llm import parse, prompts
from shapedsl.llm.run import Run
from shapedsl.llm.shapes import _n
from shapedsl.validate.applications import Triplet, extract
from shapedsl.validate.pipeline import _group_frame
from shapedsl.validate.seeddir import load_seed_dir

REPARAM_BASE = 1000


def pick_examples(triplets: list[Triplet], n: int) -> list[Triplet]:
    """At most ``n`` triplets on distinct seed shapes, spread evenly over the sorted shape ids."""
    by_shape: dict[str, Triplet] = {}
    for t in sorted(triplets, key=lambda t: (t.shape_id, t.source, t.line)):
        by_shape.setdefault(t.shape_id, t)
    ids = sorted(by_shape)
    if len(ids) <= n:
        return [by_shape[i] for i in ids]
    return [by_shape[ids[round(j * (len(ids) - 1) / (n - 1))]] for j in range(n)] if n > 1 else [by_shape[ids[0]]]


def example_text(k: int, t: Triplet, seed, info) -> str:
    boxes = seed.shapes[t.shape_id].boxes[list(t.group)]
    labels = [seed.shapes[t.shape_id].parts[i].name for i in t.group]
    w, h, d, x, y, z = _group_frame(boxes)
    masked = ", ".join(f"{p.name}=?" for p in info.signature.shape_params)
    lines = [f"Example {k}:",
             f"    CF = CoordFrame({_n(w)}, {_n(h)}, {_n(d)}, {_n(x)}, {_n(y)}, {_n(z)})",
             f"    {info.name}(CF{', ' + masked if masked else ''}) returns {len(t.group)} parts:"]
    for lab, b in zip(labels, boxes):
        lines.append(f"        {lab}: size ({_n(b[0])}, {_n(b[1])}, {_n(b[2])}), centre ({_n(b[3])}, {_n(b[4])}, {_n(b[5])})")
    return "\n".join(lines)


def function_source(interface_text: str, name: str) -> str:
    from shapedsl.llm.parse import _DEF, _segments
    lines = interface_text.splitlines()
    for s, e in _segments(lines):
        m = _DEF.match(lines[s])
        if m and m.group(3) == name:
            return "\n".join(lines[s:e]).rstrip()
    return ""


def implementation_messages(category: str, interface_text: str, name: str, examples: str) -> list:
    return [prompts.system(), prompts.user(prompts.render(
        "implementation.txt", category=category, interface=interface_text.strip(), function=name,
        examples=examples or "(no seed shape has a valid application of this function)",
        toy_implementation=prompts.text("toy/implementation.py").strip()))]


def _literal(p, v):
    """A parameter value from JSON as the program literal it becomes, or None if it does not fit."""
    if p.type is T.BOOL:
        return repr(v) if isinstance(v, bool) else None
    if p.type is T.INT:
        return repr(v) if isinstance(v, int) and not isinstance(v, bool) else \
            (repr(int(v)) if isinstance(v, float) and v.is_integer() else None)
    if p.type is T.FLOAT:
        return repr(float(v)) if isinstance(v, (int, float)) and not isinstance(v, bool) else None
    if p.type is T.STR:
        return repr(v) if isinstance(v, str) and (not p.options or v in p.options) else None
    return None


def reparam_programs(answer, examples: list[Triplet], info) -> tuple[list[tuple[int, Triplet, str]], list[str]]:
    """(example number, triplet, program source) for each usable re-parameterisation answer."""
    out, notes = [], []
    if not isinstance(answer, list):
        return out, ["the re-parameterisation answer is not a JSON list"] if answer is not None else []
    params = {p.name: p for p in info.signature.shape_params}
    for item in answer[:len(examples)]:
        if not isinstance(item, dict) or not isinstance(item.get("example"), int) \
                or not 1 <= item["example"] <= len(examples) or not isinstance(item.get("params"), dict):
            notes.append(f"re-parameterisation entry ignored: {str(item)[:80]}")
            continue
        e, t = item["example"], examples[item["example"] - 1]
        args = []
        for name, v in item["params"].items():
            lit = _literal(params[name], v) if name in params else None
            if lit is None:
                notes.append(f"example {e}: {name}={v!r} is not a value of a parameter of {info.name}(); dropped")
            else:
                args.append(f"{name}={lit}")
        call = f"{info.name}(group_parts(parts_in_shape, {list(t.group)})" + "".join(", " + a for a in args) + ")"
        src = (f"from interface import *\n\n\n# re-parameterisation answer for example {e}\n"
               f"def program(parts_in_shape: List[Part]) -> List[Part]:\n    return {call}\n")
        out.append((e, t, src))
    return out, notes


def propose(r: Run, name: str, k: int, messages: list, forbid: frozenset, rel: str, stage: str = "implementations"):
    """One proposal with its repair rounds: (final code, first reply, history)."""
    history, first = [], None
    code = ""
    for rnd in range(r.settings.repair_rounds + 1):
        tag = f"{stage}/{name}/{k}" + (f"/repair{rnd}" if rnd else "")
        reply = r.ask(tag, "implementations", messages, sample=k)
        first = first or reply
        with r.work:
            ex = parse.extract_code(reply.content, tag, reply.finish_reason, want={name}, forbid=forbid)
            diags = list(ex.diagnostics)
            if ex.code.strip():
                code = ex.code
                report = check_source(code, rel, probes=8)      # relative: the repair prompt is the same in any --out
                diags += report.diagnostics
        errors = [d for d in diags if d.severity is Severity.ERROR]
        history.append({"round": rnd, "errors": len(errors), "diagnostics": [d.header() for d in diags][:40]})
        if code and not errors:
            break
        messages = messages + [prompts.assistant(reply.content), prompts.user(prompts.render(
            "repair.txt", diagnostics=parse.render(errors[:20])))]
    return code, first, history


def run(r: Run) -> dict:
    seed = load_seed_dir(r.out)
    interface: Library = load_library(seed.interface_path)
    interface_text = seed.interface_path.read_text(encoding="utf-8")
    names = list(interface.library_functions)
    triplets = [t for t in extract(seed, interface).triplets if int(Path(t.source).stem) < REPARAM_BASE]
    items = [(f, k) for f in range(len(names)) for k in range(r.settings.k_impls)]

    def one(item) -> dict:
        f, k = item
        name = names[f]
        rec = r.done("implementations", f"{name}.{k}")
        if rec:
            return rec
        info = interface.library_functions[name]
        examples = pick_examples([t for t in triplets if t.function == name], r.settings.max_examples)
        text = "\n\n".join(example_text(i + 1, t, seed, info) for i, t in enumerate(examples))
        rel = f"implementations/{name}/{k}.py"
        code, first, history = propose(r, name, k, implementation_messages(r.category, interface_text, name, text),
                                       frozenset(names) - {name}, rel)
        rec = {"function": name, "k": k, "rounds": history, "examples": [t.shape_id for t in examples]}
        if code:
            r.write(rel, code)
        else:
            rec["why"] = "no code in any response"
        answer, notes = parse.extract_json(first.content, f"implementations/{name}/{k}")
        progs, more = reparam_programs(answer, examples, info)
        rec["reparam"] = []
        for e, t, src in progs:
            rel_app = f"applications/{t.shape_id}/{REPARAM_BASE * (f + 1) + 10 * k + e}.py"
            r.write(rel_app, src)
            rec["reparam"].append(rel_app)
        rec["notes"] = [d.header() for d in notes] + more if not progs else more
        r.record("implementations", f"{name}.{k}", rec)
        return rec

    recs = r.map(one, items, "implementations")
    return {"proposals": sum("why" not in x for x in recs),
            "clean": sum(bool(x["rounds"]) and x["rounds"][-1]["errors"] == 0 for x in recs),
            "repair_calls": sum(len(x["rounds"]) - 1 for x in recs),
            "reparam_triplets": sum(len(x["reparam"]) for x in recs)}
