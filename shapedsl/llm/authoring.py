"""Authoring the shipped cassettes (a maintainer's tool, not used by ``shapedsl design``).

No model was run to make ``examples/<category>/cassettes/``: this module plays the model.  It
answers each request of a real pipeline run (the client records it as usual) from the
hand-written material of the example: the interface, the application programs, the
implementation proposals (which already carry deliberate mistakes) and authored samplers in
``llm/authored/<category>/``, wrapped the way chat models answer, with the kinds of slips they
make, chosen deterministically per request:

- interface: the first answer copies the preamble (``class Part``) and forgets the options of
  one str parameter (SD404); the repair round fixes it;
- applications: prose and several code blocks, a missing ``from interface import *``, a copied
  ``make_part``, bare code without a fence, and variants beyond the hand-written ones with a
  group that drops a part (pruned for its Valid options) or nudged parameter values;
- implementations: a copied preamble, a usage-example block, output cut off mid-function
  (``finish_reason`` "length", fixed by the repair round), a re-parameterisation answer with a
  parameter name the function does not have; repair rounds for proposals that fail
  ``shapedsl check`` answer with the same code (models often insist), so validation rejects them;
- sampler: three authored versions, each wider in coverage than the last (the first one for
  chair is the example library's own ``sample_shape``).

Token counts in the authored usage fields are estimates (characters / 4).

Run: ``python -m shapedsl.llm.authoring examples/chair`` (rewrites that example's cassettes).
"""
from __future__ import annotations

import hashlib
import re
import shutil
import sys
import tempfile
from pathlib import Path

from shapedsl.atomic import write_atomic
from shapedsl.llm.parse import extract_code

MODELS = {"default": "authored-reasoning", "apps_extra": "authored-fast", "describe": "authored-vlm"}
CASSETTE_CONFIG = """# The models and settings these authored cassettes answer (read by --replay when no --model is given).
[models]
default = "authored-reasoning"
apps_extra = "authored-fast"
describe = "authored-vlm"
"""


def _h(tag: str) -> int:
    return int(hashlib.sha256(tag.encode()).hexdigest()[:8], 16)


def _text_of(messages: list) -> str:
    out = []
    for m in messages:
        c = m["content"]
        out.append(c if isinstance(c, str) else " ".join(p.get("text", "") for p in c))
    return "\n".join(out)


def _fence(code: str) -> str:
    return "```python\n" + code.strip() + "\n```"


class Author:
    def __init__(self, example: Path, out: Path):
        self.example = Path(example)
        self.out = Path(out)
        self.category = self.example.name
        self.authored = Path(__file__).parent / "authored" / self.category

    def __call__(self, model: str, messages: list, params: dict, timeout: float, tag: str) -> dict:
        stage, *rest = tag.split("/")
        content, finish = getattr(self, stage)(rest, messages, tag)
        return {"content": content, "finish_reason": finish,
                "usage": {"prompt_tokens": len(_text_of(messages)) // 4, "completion_tokens": len(content) // 4}}

    # ------------------------------------------------------------------ stage 0
    def describe(self, rest, messages, tag):
        from shapedsl.seeds.importers import read_shape
        shape = read_shape(self.out / "shapes" / f"{rest[0]}.json")
        counts: dict[str, list] = {}
        for p in shape.parts:
            counts.setdefault(p.label, []).append(p)
        bits = []
        for label, ps in counts.items():
            y = sum(p.center[1] for p in ps) / len(ps)
            where = "at the bottom" if y < -0.3 else "at the top" if y > 0.3 else "in the middle"
            z = sum(p.center[2] for p in ps) / len(ps)
            side = " towards the back" if z < -0.3 else " towards the front" if z > 0.3 else ""
            name = label.replace("_", " ")
            bits.append(f"{len(ps)} {name} part{'s' if len(ps) > 1 else ''} {where}{side}")
        hint = shape.description.split("Shows:")[-1].strip().rstrip(".") if "Shows:" in shape.description else ""
        opener = ["This is a", "The image shows a", "A"][_h(tag) % 3]
        text = f"{opener} {self.category} made of {len(shape.parts)} boxes: " + "; ".join(bits) + "."
        if hint:
            text += f" Overall it reads as a {self.category} with a {hint}."
        return text, "stop"

    # ------------------------------------------------------------------ stage a
    def interface(self, rest, messages, tag):
        src = (self.example / "interface.py").read_text(encoding="utf-8")
        if rest[0] == "round0":
            broken = re.sub(r'(\(str\): [^\n]*?),? one of ("[^"\n]*"(, )?)+\.?', r"\1.", src, count=1)
            preamble = ("from typing import List\n\n\nclass Part:\n    def __init__(self, name, width, height, depth, "
                        "x_pos, y_pos, z_pos):\n        self.name = name\n\n\n")
            return (f"Sure! Below is the interface for the {self.category} library. I kept every function's "
                    "parameters as fractions of its frame so programs stay scale independent.\n\n"
                    + _fence(preamble + broken.split('"""', 2)[2].lstrip("\n") if broken.startswith('"""') else preamble + broken)
                    + "\n\nEach function documents its Valid options so that part counts can be checked."), "stop"
        return ("You're right, one of the str parameters did not list its options, and I should not redefine "
                "`Part`. Here is the corrected interface:\n\n" + _fence(src)), "stop"

    # ------------------------------------------------------------------ stage b
    def applications(self, rest, messages, tag):
        sid, k = rest[0], int(rest[1])
        folder = self.example / "applications" / sid
        files = sorted(folder.glob("*.py"), key=lambda p: int(p.stem))
        src = files[k % len(files)].read_text(encoding="utf-8")
        if k >= len(files):
            if (k - len(files)) % 2 == 0:
                # drop the last index of the first group: the group size usually leaves Valid options
                src = re.sub(r"group_parts\(parts_in_shape, \[([0-9, ]*?), ([0-9]+)\]\)",
                             r"group_parts(parts_in_shape, [\1])", src, count=1)
            else:
                src = re.sub(r"=(0\.\d+)", lambda m: "=" + repr(round(float(m.group(1)) * 1.1, 3)), src)
        style = _h(tag) % 5
        if style == 0:
            return ("Looking at the part list, I can explain most parts with library functions:\n\n"
                    + _fence(src) + "\n\nThe remaining parts are rebuilt with `make_part`."), "stop"
        if style == 1:
            body = src.replace("from interface import *\n", "").strip()
            return ("```python\n" + body + "\n```\n\nYou can check it with:\n\n```python\n"
                    "parts = program(parts_in_shape)\nprint(len(parts))\n```"), "stop"
        if style == 2:
            return src, "stop"
        if style == 3:
            pre = ("def make_part(name, width, height, depth, x_pos, y_pos, z_pos):\n"
                   "    return Part(name, width, height, depth, x_pos, y_pos, z_pos)\n\n\n")
            body = src.replace("from interface import *\n", "")
            return "Here is my program:\n\n" + _fence("from interface import *\n\n" + pre + body), "stop"
        return ("**Program**\n\n" + _fence(src) + "\n\n- Groups follow the part indices above.\n"
                "- Parameter values are estimated from the part sizes."), "stop"

    # ------------------------------------------------------------------ stage c
    def _proposal(self, name: str, k: int) -> str:
        return (self.example / "implementations" / name / f"{k % 4}.py").read_text(encoding="utf-8")

    def _reparam(self, name: str, bad_name: bool) -> str:
        import json

        from shapedsl.library import load_library
        from shapedsl.llm.implementations import REPARAM_BASE, pick_examples
        from shapedsl.validate.applications import extract
        from shapedsl.validate.seeddir import load_seed_dir
        seed = load_seed_dir(self.out)
        interface = load_library(seed.interface_path)
        ts = [t for t in extract(seed, interface).triplets
              if t.function == name and int(Path(t.source).stem) < REPARAM_BASE]
        answer = []
        for e, t in enumerate(pick_examples(ts, 4), 1):
            ps = {n: (round(v, 3) if isinstance(v, float) else v) for n, v in t.params.items()}
            if bad_name and e == 1 and ps:
                first = next(iter(ps))
                ps[first + "_ratio"] = ps.pop(first)
            answer.append({"example": e, "params": ps})
        return "```json\n" + json.dumps(answer, indent=1) + "\n```"

    def implementations(self, rest, messages, tag, reparam: bool = True):
        name, k = rest[0], int(rest[1])
        src = self._proposal(name, k)
        if len(rest) > 2:                       # a repair round
            last = _text_of(messages[-1:])
            if any(c in last for c in ("LLM101", "LLM102", "LLM109")):
                return ("Apologies, my previous answer was cut off. Here is the complete function:\n\n"
                        + _fence(src)), "stop"
            return ("I reviewed the diagnostics; the function follows the design and I believe it is correct. "
                    "Here it is again, with comments:\n\n" + _fence(src)), "stop"
        style = _h(tag) % 5
        rp = ("\n\nParameter values for the examples:\n\n" + self._reparam(name, style == 4)) if reparam else ""
        if style == 1:
            pre = ("class CoordFrame:\n    def __init__(self, width, height, depth, x_pos, y_pos, z_pos):\n"
                   "        self.width = width\n\n\n"
                   "def make_part(name, width, height, depth, x_pos, y_pos, z_pos):\n"
                   "    return Part(name, width, height, depth, x_pos, y_pos, z_pos)\n\n\n")
            return ("Here is an implementation (the helper classes are included for completeness):\n\n"
                    + _fence(pre + src) + rp), "stop"
        if style == 2:
            return (f"Here's `{name}`:\n\n" + _fence(src) + "\n\nExample usage:\n\n```python\n"
                    f"cf = CoordFrame(1.0, 0.5, 1.0, 0.0, -0.25, 0.0)\nparts = {name}(cf)\nprint(len(parts))\n```"
                    + rp), "stop"
        if style == 3 and reparam:
            lines = src.splitlines()
            cut = "\n".join(lines[: max(3, int(len(lines) * 0.6))])
            return f"Let me implement `{name}` step by step.\n\n```python\n{cut}\n", "length"
        return (f"To implement `{name}`, I compute every size as a fraction of the frame.\n\n"
                + _fence(src) + rp), "stop"

    def baseline(self, rest, messages, tag):
        """An LLM that never saw the seed shapes writes one of its usual implementations, in no
        particular order.  The proposals on disk put the one that validates first (proposal 0),
        so answering request k with proposal k would hand the baseline, which keeps the first
        proposal that checks clean, the validated body every time; a fixed per-function
        permutation (a hash of the name, never chosen by outcome) gives it the order instead."""
        name, k = rest[0], int(rest[1])
        order = sorted(range(4), key=lambda i: _h(f"baseline order {name} {i}"))
        return self.implementations([name, str(order[k % 4]), *rest[2:]], messages, tag, reparam=False)

    # ------------------------------------------------------------------ sampler
    def sampler(self, rest, messages, tag):
        rnd = int(rest[0].replace("round", ""))
        path = self.authored / f"sampler_{rnd}.py"
        if path.is_file():
            src = path.read_text(encoding="utf-8")
        else:                                   # the example library's own sampler
            from shapedsl.llm.implementations import function_source
            lib = (self.example / "library.py").read_text(encoding="utf-8")
            src = "import random\n\n\n" + function_source(lib, "sample_shape")
        lead = ["Here is a sampler that combines the library functions:",
                "Thanks for the report. I widened the parameter ranges and added the missing options:",
                "Good points. This version also uses the functions and options the report lists as unused:"][min(rnd, 2)]
        return lead + "\n\n" + _fence(src), "stop"


def author(example: Path, k_apps: int = 5, k_impls: int = 4) -> dict:
    """Rewrite ``example/cassettes`` by running the whole pipeline against :class:`Author`."""
    from shapedsl.llm.cassette import Cassette
    from shapedsl.llm.client import ClientConfig, LLMClient
    from shapedsl.llm.pipeline import run_design
    from shapedsl.llm.run import STAGES, Models, Run, Settings
    example = Path(example)
    cassettes = example / "cassettes"
    shutil.rmtree(cassettes, ignore_errors=True)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run"
        client = LLMClient(ClientConfig(concurrency=1), Cassette(cassettes, "record"),
                           transport=Author(example, out))
        r = Run(out, client, Models(**MODELS), Settings(k_apps=k_apps, k_impls=k_impls))
        summary = run_design(r, example / "design.md", example / "shapes", STAGES, echo=print)
        r.client.usage.by_stage.clear()          # the LLM-only baseline (design --baseline)
        run_design(r, example / "design.md", None, ("interface", "baseline"), echo=print)
    write_atomic(cassettes / "config.toml", CASSETTE_CONFIG, make_dirs=True)
    write_atomic(cassettes / "README.md", README.format(category=example.name), make_dirs=True)
    return summary


README = """# Authored cassettes for the {category} example

These responses were **authored, not recorded**: no language model was run. They were written
by `python -m shapedsl.llm.authoring examples/{category}` (see `llm/authoring.py`), which plays
the model for every request of a real `shapedsl design` run: it answers from this example's
hand-written interface, applications and implementation proposals (which carry deliberate
mistakes, see the example's README) and from authored samplers, wrapped the way chat models
answer (prose, several code blocks, copied preambles, truncated output, a parameter name that
does not exist), so the whole pipeline, its parsing diagnostics and its repair rounds run on
them. Token counts are estimates (characters / 4).

Replay them fully offline (the models are read from `config.toml`):

```
shapedsl design --intent examples/{category}/design.md --shapes examples/{category}/shapes \\
    --out out/design-{category} --replay examples/{category}/cassettes
```

Each `*.json` file is one request (its tag, key, model, parameters and messages; long texts in
`blobs/`, images by the hash of their pixels) and its response.
"""


if __name__ == "__main__":  # pragma: no cover - a maintainer's tool
    for arg in sys.argv[1:]:
        print(author(Path(arg)))
