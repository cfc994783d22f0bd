"""Program tokens derived from a library's typed signatures, and the decoding grammar.

A program is a sequence of calls; each call is a function token followed by one token per
*slot* of that function, and the sequence ends with ``<end>``:

* a library function ``f(CF, p1, ..., pn)``: ``fn:f``, the frame (3 size slots, then 3 position
  slots), then one slot per parameter in signature order;
* a leftover ``make_part(label, w, h, d, x, y, z)``: ``make_part``, a ``label:`` slot, 3 sizes,
  3 positions.

Values are tokens by type (the vocabulary is the union; the grammar restricts each slot):

====================  ==========================================================================
frame / part size     ``size:k``, k = 1..40: k/40 of the shape's bounding-box extent on that axis
frame / part centre   ``pos:k``, k = 0..40: bbox min + k/40 of the extent on that axis
float parameter       ``float:k``, k = 0..20: lo + k/20 (hi - lo) over its documented range
                      (no documented range: [min(0, default), max(1, default)])
int parameter         ``int:n``, one per integer of its documented range (none: 0..10 and default)
bool parameter        ``bool:False`` / ``bool:True``
enum (str) parameter  ``enum:<option>``, one per documented option
make_part label       ``label:<l>``, the labels of the library's seed shapes, and ``part``
====================  ==========================================================================

The bin counts are settings (``Config.size_bins`` etc.).  A ``str`` parameter without documented
options, or a parameter of another type, is not a slot: it keeps its default (a function where
such a parameter has no default is left out of the vocabulary; ``Tokenizer.skipped`` says why).
Masks: :meth:`Tokenizer.allowed` is the set of tokens the grammar accepts next, so any sequence
sampled under it decodes to a well-typed program that fits ``max_tokens``.
"""
from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Optional, Sequence

import numpy as np

from shapedsl.ir import T
from shapedsl.library import Library
from shapedsl.sampling import Call
from shapedsl.values import CoordFrame, Part, bounding_frame

PAD, BOS, END = 0, 1, 2
SPECIALS = ("<pad>", "<bos>", "<end>")
MAKE_PART = "make_part"
DEFAULT_LABEL = "part"
INT_FALLBACK = (0, 10)


class TokenizeError(ValueError):
    """A program the tokenizer cannot express (unknown function, wrong token in a sequence)."""


@dataclass(frozen=True)
class Slot:
    kind: str                       # "size" | "pos" | "float" | "int" | "bool" | "enum" | "label"
    name: str                       # parameter name ("" for frame slots)
    axis: int = 0                   # size / pos slots
    lo: float = 0.0                 # float slots
    hi: float = 1.0
    values: tuple = ()              # int / bool / enum / label slots: the values, in order


def library_hash(lib: Library) -> str:
    """SHA-256 of the library's source with its sampler functions (``sample_shape*``) cut out:
    what programs mean.  Editing a sampler keeps trained models loadable; editing anything
    else (a function, a constant, an import) makes them refuse the library."""
    lines = lib.source.split("\n")
    for name, info in lib.functions.items():
        if name.startswith("sample_shape"):
            sp = info.defn.span
            for i in range(sp.line - 1, min(sp.end_line, len(lines))):
                lines[i] = ""
    return hashlib.sha256("\n".join(lines).encode("utf-8")).hexdigest()


def seed_labels(library_dir: str | Path) -> list[str]:
    """The part labels of the seed shapes beside a library (``shapes/*.json``)."""
    labels: set[str] = set()
    for f in sorted(Path(library_dir).glob("shapes/*.json")):
        try:
            obj = json.loads(f.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            continue
        for p in obj.get("parts", []) if isinstance(obj, dict) else []:
            if isinstance(p, dict) and isinstance(p.get("label"), str) and len(p["label"]) <= 64:
                labels.add(p["label"])
    return sorted(labels)


def _float_range(p) -> tuple[float, float]:
    if p.range is not None and p.range[1] > p.range[0]:
        return float(p.range[0]), float(p.range[1])
    d = float(p.default) if p.has_default and type(p.default) in (int, float) else 0.0
    return min(0.0, d), max(1.0, d)


def _int_values(p) -> tuple:
    if p.range is not None and p.range[1] >= p.range[0] and p.range[1] - p.range[0] <= 256:
        return tuple(range(math.ceil(p.range[0]), math.floor(p.range[1]) + 1))
    vals = set(range(INT_FALLBACK[0], INT_FALLBACK[1] + 1))
    if p.has_default and type(p.default) is int:
        vals.add(p.default)
    return tuple(sorted(vals))


class Tokenizer:
    """The vocabulary and grammar of one library's programs (see the module doc-string)."""

    def __init__(self, lib: Library, labels: Sequence[str] = (), size_bins: int = 40,
                 position_bins: int = 40, float_bins: int = 20, max_tokens: int = 128):
        self.size_bins, self.position_bins, self.float_bins = size_bins, position_bins, float_bins
        self.max_tokens = max_tokens
        self.labels = tuple(sorted(set(labels) | {DEFAULT_LABEL}))
        self.slots: dict[str, tuple[Slot, ...]] = {}
        self.skipped: dict[str, str] = {}
        frame = tuple(Slot("size", "", a) for a in range(3)) + tuple(Slot("pos", "", a) for a in range(3))
        for name, info in lib.library_functions.items():
            if name.startswith("sample_shape"):         # sampler versions are not program calls
                continue
            slots, why = list(frame), None
            for p in info.signature.shape_params:
                if p.type is T.FLOAT:
                    lo, hi = _float_range(p)
                    slots.append(Slot("float", p.name, lo=lo, hi=hi))
                elif p.type is T.INT:
                    slots.append(Slot("int", p.name, values=_int_values(p)))
                elif p.type is T.BOOL:
                    slots.append(Slot("bool", p.name, values=(False, True)))
                elif p.type is T.STR and p.options:
                    slots.append(Slot("enum", p.name, values=tuple(p.options)))
                elif not p.has_default:
                    why = f"parameter '{p.name}' ({p.type.value}) has no token type and no default"
            if why:
                self.skipped[name] = why
            else:
                self.slots[name] = tuple(slots)
        self.slots[MAKE_PART] = (Slot("label", "label", values=self.labels),) + frame
        vocab = list(SPECIALS) + [f"fn:{n}" for n in self.slots if n != MAKE_PART] + [MAKE_PART]
        vocab += [f"label:{v}" for v in self.labels]
        vocab += [f"size:{k}" for k in range(1, size_bins + 1)]
        vocab += [f"pos:{k}" for k in range(position_bins + 1)]
        vocab += [f"float:{k}" for k in range(float_bins + 1)]
        ints = sorted({v for s in self._all_slots() if s.kind == "int" for v in s.values})
        vocab += [f"int:{v}" for v in ints] + ["bool:False", "bool:True"]
        vocab += [f"enum:{v}" for v in dict.fromkeys(v for s in self._all_slots() if s.kind == "enum"
                                                     for v in s.values)]
        self._init_vocab(vocab)
        longest = max(len(s) for s in self.slots.values()) + 2
        if max_tokens < longest:
            raise ValueError(f"max_tokens={max_tokens} is shorter than the longest call ({longest} tokens)")

    def _all_slots(self):
        return (s for slots in self.slots.values() for s in slots)

    def _init_vocab(self, vocab: list[str]) -> None:
        self.vocab = tuple(vocab)
        self.index = {t: i for i, t in enumerate(self.vocab)}
        if len(self.index) != len(self.vocab):
            raise ValueError("duplicate tokens in the vocabulary")
        self.fn_token = {n: self.index[MAKE_PART if n == MAKE_PART else f"fn:{n}"] for n in self.slots}
        self.token_fn = {i: n for n, i in self.fn_token.items()}
        self._slot_masks: dict[Slot, np.ndarray] = {}
        for s in self._all_slots():
            if s not in self._slot_masks:
                m = np.zeros(len(self.vocab), dtype=bool)
                m[[self.index[t] for t in self._slot_tokens(s)]] = True
                self._slot_masks[s] = m

    def _slot_tokens(self, s: Slot) -> list[str]:
        if s.kind == "size":
            return [f"size:{k}" for k in range(1, self.size_bins + 1)]
        if s.kind == "pos":
            return [f"pos:{k}" for k in range(self.position_bins + 1)]
        if s.kind == "float":
            return [f"float:{k}" for k in range(self.float_bins + 1)]
        return [f"{s.kind}:{v}" for v in s.values]

    # ------------------------------------------------------------ serialisation
    def to_dict(self) -> dict:
        return {"vocab": list(self.vocab), "labels": list(self.labels), "size_bins": self.size_bins,
                "position_bins": self.position_bins, "float_bins": self.float_bins,
                "max_tokens": self.max_tokens}

    @classmethod
    def from_dict(cls, lib: Library, d: dict) -> "Tokenizer":
        tok = cls(lib, d["labels"], d["size_bins"], d["position_bins"], d["float_bins"], d["max_tokens"])
        if list(tok.vocab) != list(d["vocab"]):
            raise TokenizeError("the library's signatures give a different vocabulary than the checkpoint's")
        return tok

    def __len__(self) -> int:
        return len(self.vocab)

    def call_length(self, name: str) -> int:
        return 1 + len(self.slots[name])

    # ------------------------------------------------------------ values <-> tokens
    def _value_token(self, s: Slot, v, bbox: CoordFrame) -> int:
        if s.kind == "size":
            ext = bbox.dimensions[s.axis]
            k = min(self.size_bins, max(1, round(float(v) / ext * self.size_bins)))
            return self.index[f"size:{k}"]
        if s.kind == "pos":
            ext = bbox.dimensions[s.axis]
            lo = bbox.position[s.axis] - ext / 2
            k = min(self.position_bins, max(0, round((float(v) - lo) / ext * self.position_bins)))
            return self.index[f"pos:{k}"]
        if s.kind == "float":
            k = min(self.float_bins, max(0, round((float(v) - s.lo) / (s.hi - s.lo) * self.float_bins)))
            return self.index[f"float:{k}"]
        if s.kind == "int":
            v = min(s.values, key=lambda x: (abs(x - v), x))
            return self.index[f"int:{v}"]
        if s.kind == "bool":
            return self.index[f"bool:{bool(v)}"]
        if s.kind == "label":
            return self.index[f"label:{self.label_for(v)}"]
        if v not in s.values:
            raise TokenizeError(f"'{s.name}' = {v!r} is not one of its options {list(s.values)}")
        return self.index[f"enum:{v}"]

    def _token_value(self, s: Slot, tok: int, bbox: CoordFrame):
        text = self.vocab[tok]
        body = text.split(":", 1)[1]
        if s.kind == "size":
            return round(int(body) / self.size_bins * bbox.dimensions[s.axis], 6)
        if s.kind == "pos":
            ext = bbox.dimensions[s.axis]
            return round(bbox.position[s.axis] - ext / 2 + int(body) / self.position_bins * ext, 6)
        if s.kind == "float":
            return round(s.lo + int(body) / self.float_bins * (s.hi - s.lo), 6)
        if s.kind == "int":
            return int(body)
        if s.kind == "bool":
            return body == "True"
        return body

    def label_for(self, name: Optional[str]) -> str:
        """A part name as a label token: itself when known, else the longest known label it
        starts with (``leg_front_left`` -> ``leg``), else ``part``."""
        if name in self.labels:
            return name
        prefixes = [lab for lab in self.labels if name and name.startswith(lab)]
        return max(prefixes, key=len) if prefixes else DEFAULT_LABEL

    # ------------------------------------------------------------ programs
    def encode(self, calls: Sequence[Call], bbox: CoordFrame) -> list[int]:
        """Token ids of a program (no ``<bos>``; ends with ``<end>``)."""
        out: list[int] = []
        for c in calls:
            if c.function not in self.slots:
                why = self.skipped.get(c.function, "not a library function")
                raise TokenizeError(f"cannot tokenize a call of '{c.function}': {why}")
            out.append(self.fn_token[c.function])
            frame = c.frame.as_tuple()
            for s in self.slots[c.function]:
                if s.kind in ("size", "pos"):
                    v = frame[s.axis + (3 if s.kind == "pos" else 0)]
                elif s.kind == "label":
                    v = c.params.get("label")
                else:
                    v = c.params[s.name]
                out.append(self._value_token(s, v, bbox))
        out.append(END)
        if len(out) > self.max_tokens:
            raise TokenizeError(f"program is {len(out)} tokens (max_tokens={self.max_tokens})")
        return out

    def decode(self, ids: Sequence[int], bbox: CoordFrame) -> list[Call]:
        """Calls of a token sequence (``<bos>`` optional, stops at ``<end>``); parts left empty."""
        ids = list(ids)
        if ids and ids[0] == BOS:
            ids = ids[1:]
        st, calls, cur, vals = self.start(), [], None, []
        for t in ids:
            if not self.allowed(st)[t]:
                raise TokenizeError(f"token {self.vocab[t] if 0 <= t < len(self.vocab) else t!r} "
                                    f"is not allowed at position {st.used}")
            if t == END:
                break
            if st.fn is None:
                cur, vals = self.token_fn[t], []
            else:
                vals.append(self._token_value(self.slots[st.fn][st.slot], t, bbox))
            st = self.step(st, t)
            if st.fn is None:
                calls.append(self._call(cur, vals))
        return calls

    def _call(self, name: str, vals: list) -> Call:
        slots = self.slots[name]
        size = [v for s, v in zip(slots, vals) if s.kind == "size"]
        pos = [v for s, v in zip(slots, vals) if s.kind == "pos"]
        params = {s.name: v for s, v in zip(slots, vals) if s.kind not in ("size", "pos")}
        return Call(name, CoordFrame(*size, *pos), params, ())

    def quantise(self, calls: Sequence[Call], bbox: CoordFrame) -> list[Call]:
        return self.decode(self.encode(calls, bbox), bbox)

    # ------------------------------------------------------------ grammar
    def start(self) -> "DecodeState":
        return DecodeState(None, 0, 0, 0, False)

    def allowed(self, st: "DecodeState") -> np.ndarray:
        """Boolean mask over the vocabulary: the tokens the grammar accepts next."""
        if st.done:
            return np.zeros(len(self.vocab), dtype=bool)
        if st.fn is not None:
            return self._slot_masks[self.slots[st.fn][st.slot]]
        m = np.zeros(len(self.vocab), dtype=bool)
        room = self.max_tokens - st.used - 1            # keep one token for <end>
        for name in self.slots:
            if self.call_length(name) <= room:
                m[self.fn_token[name]] = True
        m[END] = st.calls > 0 or not m.any()
        return m

    def step(self, st: "DecodeState", tok: int) -> "DecodeState":
        if tok == END and st.fn is None:
            return DecodeState(None, 0, st.used + 1, st.calls, True)
        if st.fn is None:
            return DecodeState(self.token_fn[tok], 0, st.used + 1, st.calls, False)
        nxt = st.slot + 1
        if nxt == len(self.slots[st.fn]):
            return DecodeState(None, 0, st.used + 1, st.calls + 1, False)
        return DecodeState(st.fn, nxt, st.used + 1, st.calls, False)


@dataclass(frozen=True)
class DecodeState:
    fn: Optional[str]       # the function whose slots are being filled (None: a call starts next)
    slot: int
    used: int               # program tokens so far
    calls: int
    done: bool


def make_part_call(part: Part, label: Optional[str] = None) -> Call:
    """A leftover part as a call: its box is the frame, its label the one parameter."""
    return Call(MAKE_PART, CoordFrame(*part.as_tuple()), {"label": label if label is not None else part.name},
                (part,))


def shape_bbox(parts: Sequence[Part]) -> CoordFrame:
    return bounding_frame(parts)
