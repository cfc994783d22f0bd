"""The coverage report of a sampler over its library (``shapedsl sampler-report``).

``n`` programs are sampled (seeds 0, 1, ...) and measured:

- functions: how often each library function is called; the unused ones;
- parameters: for str and bool parameters the values used out of the possible ones, for int
  parameters the values used out of the documented range, for float parameters the fraction
  of the documented range between the smallest and largest value used;
- structures: per function the part counts it produced, out of the counts its Valid options
  can give over every combination of its discrete parameters (bounded enumeration);
- distance to the seed programs: a program's *structure* is the multiset of its calls, each
  call reduced to the function name and its discrete (str, bool, int) parameter values; two
  structures are compared by the multiset Jaccard distance ``1 - |A & B| / |A | B|``.
  ``seed_to_sample`` is the mean over seed programs of the distance to the nearest sample
  (0: the sampler produces every seed structure), ``sample_to_seed`` the mean over samples of
  the distance to the nearest seed program (0: every sample has a seed's structure), and
  ``seed_structures_hit`` the fraction of seed structures produced exactly.
"""
from __future__ import annotations

import itertools
from collections import Counter
from typing import Optional

from shapedsl.diagnostics import ShapeDSLError
from shapedsl.ir import T
from shapedsl.library import Library, compile_library
from shapedsl.llm.parse import _DEF, _segments, judge_import

MAX_COMBOS = 512
MEASURE = ("a program's structure is the multiset of its library calls, each reduced to the function and its "
           "str, bool and int parameter values; two structures are compared by the multiset Jaccard distance "
           "1 - |A & B| / |A | B| (0: the same calls, 1: none shared)")


def compose(library_source: str, extra_source: str) -> str:
    """A library with a sampler or program appended: the extra's ``from library import *`` lines
    dropped, its other imports moved to the top, the library's own definitions of the functions
    the extra defines (an example library's ``sample_shape``) left out."""
    lines = extra_source.splitlines()
    verdicts = {ln: judge_import(ln) for ln in set(lines) if ln.startswith(("import ", "from "))}
    imports = [ln for ln in lines if verdicts.get(ln) is not None and not verdicts[ln].library]
    keep = [ln for ln in lines if verdicts.get(ln) is None]
    redefined = set(defined(extra_source))
    lib_lines = library_source.splitlines()
    drop = {k for s, e in _segments(lib_lines) if _def_name(lib_lines[s]) in redefined for k in range(s, e)}
    library = "\n".join(ln for k, ln in enumerate(lib_lines) if k not in drop)
    return "\n".join(imports + [library.rstrip(), "", ""] + keep).strip() + "\n"


def _def_name(line: str) -> Optional[str]:
    m = _DEF.match(line)
    return m.group(3) if m and m.group(2) == "def" else None


def defined(source: str) -> list[str]:
    """The top-level functions of a source text, in order (text analysis: nothing runs)."""
    lines = source.splitlines()
    return [n for n in (_def_name(lines[s]) for s, _ in _segments(lines)) if n]


def _discrete(info) -> list:
    return [p for p in info.signature.shape_params if p.type in (T.STR, T.BOOL, T.INT)]


def _values(p) -> Optional[list]:
    if p.type is T.BOOL:
        return [False, True]
    if p.type is T.STR:
        return list(p.options) or None
    if p.type is T.INT and p.range is not None:
        lo, hi = int(p.range[0]), int(p.range[1])
        return list(range(lo, hi + 1)) if hi - lo <= 32 else None
    return None


def call_token(call, lib: Library) -> tuple:
    info = lib.functions[call.function]
    return (call.function,) + tuple((p.name, call.params.get(p.name)) for p in _discrete(info))


def jaccard(a: Counter, b: Counter) -> float:
    union = sum((a | b).values())
    return 0.0 if union == 0 else 1.0 - sum((a & b).values()) / union


def achievable_counts(lib: Library, name: str) -> Optional[list[int]]:
    info = lib.functions[name]
    ps = _discrete(info)
    domains = [_values(p) for p in ps]
    if any(d is None for d in domains):
        return None
    counts: set[int] = set()
    for combo in itertools.islice(itertools.product(*domains), MAX_COMBOS):
        try:
            counts.update(lib.valid_options(name, **dict(zip((p.name for p in ps), combo))) or ())
        except ShapeDSLError:
            continue
    return sorted(counts)


def seed_structures(library_source: str, programs: dict[str, str]) -> dict[str, Counter]:
    """Structures of the seed programs (each run as ``program()`` composed with the library)."""
    out = {}
    for sid, src in sorted(programs.items()):
        try:
            lib = compile_library(compose(library_source, src), f"<seed program {sid}>")
            _, calls = lib.call_traced("program")
        except ShapeDSLError:
            continue
        out[sid] = Counter(call_token(c, lib) for c in calls)
    return out


def coverage(lib: Library, n: int = 200, seed: int = 0, seeds: Optional[dict[str, Counter]] = None) -> dict:
    functions = lib.library_functions
    uses: Counter = Counter()
    values: dict[str, dict[str, list]] = {f: {p.name: [] for p in functions[f].signature.shape_params} for f in functions}
    counts: dict[str, set] = {f: set() for f in functions}
    structures: list[Counter] = []
    made = 0
    errors: Optional[str] = None
    try:
        for prog in lib.sample(n, seed=seed):
            made += 1
            structures.append(Counter(call_token(c, lib) for c in prog.calls if c.function in functions))
            for c in prog.calls:
                if c.function not in functions:
                    continue
                uses[c.function] += 1
                counts[c.function].add(len(c.parts))
                for k, v in c.params.items():
                    values[c.function].setdefault(k, []).append(v)
    except ShapeDSLError as exc:
        errors = str(exc)
    report = {"samples": made, "requested": n, "error": errors, "functions": {}, "unused": []}
    if made < n and errors is None:
        report["error"] = f"only {made} of {n} runs succeeded (the other seeds raised)"
    for f, info in functions.items():
        params = {}
        for p in info.signature.shape_params:
            seen = values[f].get(p.name, [])
            dom = _values(p)
            if p.type is T.FLOAT:
                lo, hi = (p.range if p.range else (None, None))
                span = (max(seen) - min(seen)) if seen else 0.0
                frac = round(span / (hi - lo), 4) if seen and lo is not None and hi > lo else None
                params[p.name] = {"type": "float", "range": list(p.range) if p.range else None,
                                  "min": min(seen) if seen else None, "max": max(seen) if seen else None,
                                  "range_covered": frac}
            else:
                used = sorted({v for v in seen if isinstance(v, (str, int, bool))}, key=repr)
                params[p.name] = {"type": p.type.name.lower(), "used": used,
                                  "missing": [v for v in dom if v not in used] if dom else None}
        report["functions"][f] = {"calls": uses[f], "params": params, "part_counts": sorted(counts[f]),
                                  "achievable_part_counts": achievable_counts(lib, f)}
        if not uses[f]:
            report["unused"].append(f)
    if seeds:
        seed_list = list(seeds.values())
        report["distance"] = {
            "measure": MEASURE,
            "seed_programs": len(seed_list),
            "seed_to_sample": round(sum(min((jaccard(s, x) for x in structures), default=1.0)
                                        for s in seed_list) / len(seed_list), 4),
            "sample_to_seed": round(sum(min(jaccard(x, s) for s in seed_list) for x in structures)
                                    / max(1, len(structures)), 4) if structures else None,
            "seed_structures_hit": round(sum(any(jaccard(s, x) == 0 for x in structures) for s in seed_list)
                                         / len(seed_list), 4)}
    return report


def render(report: dict) -> str:
    out = [f"samples: {report['samples']} of {report['requested']}" + (f"; error: {report['error']}" if report['error'] else "")]
    for f, fr in report["functions"].items():
        out.append(f"{f}: {fr['calls']} calls; part counts {fr['part_counts']}"
                   + (f" of achievable {fr['achievable_part_counts']}" if fr['achievable_part_counts'] is not None else ""))
        for name, p in fr["params"].items():
            if p["type"] == "float":
                rng = p["range"]
                if p["min"] is None:
                    out.append(f"    {name} (float): never used")
                    continue
                out.append(f"    {name} (float): used {p['min']:.3g}..{p['max']:.3g}" +
                           (f" of [{rng[0]}, {rng[1]}], {p['range_covered']:.0%} of the range" if rng and p['range_covered'] is not None else ""))
            else:
                miss = p["missing"]
                out.append(f"    {name} ({p['type']}): used {p['used']}" + (f"; never used: {miss}" if miss else ""))
    if report["unused"]:
        out.append("functions never used: " + ", ".join(report["unused"]))
    d = report.get("distance")
    if d:
        out.append(f"structure distance to the {d['seed_programs']} seed programs: seed programs to their nearest "
                   f"sample {d['seed_to_sample']}, samples to their nearest seed program {d['sample_to_seed']}, "
                   f"seed structures produced exactly {d['seed_structures_hit']:.0%}")
        out.append(f"    ({d['measure']})")
    return "\n".join(out)
