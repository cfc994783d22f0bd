"""What a sampler module (``sampler``) generates differently from a grid module: parts
that carry their origin, name, int fields and identity (``rt_sample.SPART_T``), and calls
that keep CPython's order of evaluation and record the sampler's library calls.

A library function called from the sampler's own body is what the interpreter traces (its
outermost library calls): each such call site gets a wrapper that sets the run's origin (the
parts made under the call are attributed to it), calls, records the call (site index,
arguments in signature order with defaults, the parts it returned) and clears the origin.
A library function called from a helper of the sampler would be traced too, through a
function the generator shares with library callers; that declines, as does a call record of a
value the record cannot hold (an int-or-float, a frame of non-float fields).
"""
from __future__ import annotations

from shapedsl import ir
from shapedsl.analysis.lattice import FLOAT, INT
from shapedsl.backends.numba.types import Unsupported


def in_order(order: list) -> bool:
    """Whether arguments bound in parameter order are also in source order (``order``: each
    parameter's argument index in source order, None for a default)."""
    given = [o for o in order if o is not None]
    return given == sorted(given)


def sampler_part(gen, fields: list, label, node, label_first: bool = False) -> str:
    """``Part(...)`` / ``make_part(...)`` in a sampler module: the 10-field part of
    ``rt_sample.mkpart_s``, label and fields evaluated in CPython's order."""
    mask = 0
    for k, a in enumerate(fields):
        t = gen.ft.of(a)
        if t == INT:
            mask |= 1 << k
        elif t != FLOAT:
            raise Unsupported(f"a part field whose Python type is not known to be int or float ({t})", node.span)
    if label_first:
        name = _label(gen, label, node)
        nums = [gen.number(a) for a in fields]
        return f"mkpart_sn({name}, {', '.join(nums)}, {mask}, st)"
    nums = [gen.number(a) for a in fields]
    name = _label(gen, label, node)
    return f"mkpart_s({', '.join(nums)}, {name}, {mask}, st)"


def _label(gen, label, node) -> str:
    if label is None or isinstance(label, ir.Const) and label.value is None:
        return "-1"
    if isinstance(label, ir.Const) and isinstance(label.value, str):
        return str(gen.mod.enum_index(label.value))
    code, t = gen.expr(label)
    if t not in ("S", "E", "FS"):         # an f-string's code is its name record (fstring_name)
        raise Unsupported(f"a part name of type {t} in a sampler", node.span)
    return code


_NAME_KINDS = {"i": "i", "b": "b", "E": "E", "S": "E", "f": "f"}


def fstring_name(gen, node: ir.FString, fields: list) -> str:
    """An f-string in a sampler module (``fields``: its fields' code and type, generated in
    order): its fields' values go to the run's name record (``tr[2]``, ``tr[3]``) and the
    decoder formats them as CPython does, where the string becomes a part's name; its value
    here is -2 - the record's position.  The template (text, and each field's kind,
    conversion and spec) is the module's ``templates[k]``."""
    mod = gen.mod
    pieces, codes, body = [], [], []
    values = iter(fields)
    for piece in node.parts:
        if isinstance(piece, str):
            pieces.append(piece)
            continue
        code, t = next(values)
        if "{" in piece.spec or "}" in piece.spec or piece.conversion not in ("", "r", "s", "a"):
            # the decoder formats with str.format: a spec is data there, never a field
            raise Unsupported("an f-string field with a nested format spec in a sampler", piece.span)
        kind = _NAME_KINDS.get(t)
        if kind is None:
            raise Unsupported(f"an f-string with a field of type {t} in a sampler", piece.span)
        a = f"a{len(codes)}"
        codes.append(code)
        pieces.append((kind, piece.conversion, piece.spec))
        if kind == "f":
            body += ["    ni.append(len(nf))", f"    nf.append({a})"]
        else:
            body.append(f"    ni.append(np.int64({a}))")
    k = len(mod.templates)
    mod.templates.append(tuple(pieces))
    name = mod.fresh("fsn")
    head = f"@njit(cache=True)\ndef {name}({''.join(f'a{i}, ' for i in range(len(codes)))}tr):"
    lines = [head, "    nf, ni = tr[2], tr[3]", "    k = len(ni)", f"    ni.append({k})"] + body + ["    return -2 - k"]
    mod.chunks.append("\n".join(lines) + "\n")
    return f"{name}({''.join(c + ', ' for c in codes)}tr)"


def sampler_call(gen, node, defn: ir.FunctionDef, ident: str, ret, codes: list, types: list, order: list):
    """The call of a module function in a sampler module: direct where its arguments are in
    source order and it is not traced; else through a wrapper taking them in source order."""
    mod = gen.mod
    if defn.name == mod.sampler:
        raise Unsupported("a call of the sampler itself", node.span)
    library = defn.kind == "library"
    if library and not gen.traced and gen.defn.kind != "library":
        raise Unsupported(f"{defn.name} is called from a helper of the sampler (a traced call only the "
                          "interpreter records)", node.span)
    traced = library and gen.traced
    if not traced and in_order(order):
        return f"{ident}({''.join(c + ', ' for c in codes)}st, rs, tr)", ret
    given = [None] * sum(o is not None for o in order)
    for k, o in enumerate(order):
        if o is not None:
            given[o] = codes[k]
    inner = [f"s{o}" if o is not None else codes[k] for k, o in enumerate(order)]
    name = mod.fresh("site")
    head = f"@njit(cache=True)\ndef {name}({''.join(f's{i}, ' for i in range(len(given)))}st, rs, tr):"
    lines = [head]
    if traced:
        if ret != "L":
            raise Unsupported(f"{defn.name} does not return a list of parts on every path", node.span)
        record = []
        for p, t, v in zip(defn.params, types, inner):
            if t == "F":
                record.append(f"rec_frame(tf, {v})")
            elif t == "f":
                record.append(f"tf.append({v})")
            elif t in ("i", "E"):
                record.append(f"ti.append({v})")
            elif t == "b":
                record.append(f"ti.append(np.int64({v}))")
            else:
                raise Unsupported(f"argument {p.name} of {defn.name} is a {t}: the call record cannot hold it",
                                  node.span)
        fid = mod.origins.setdefault(defn.name, len(mod.origins))
        lines.append(f"    st[ORIGIN] = {fid}")
        lines.append(f"    res = {ident}({''.join(a + ', ' for a in inner)}st, rs, tr)")
        lines += ["    st[ORIGIN] = -1", "    tf, ti = tr[0], tr[1]", f"    ti.append({len(mod.sites)})"]
        lines += ["    " + r for r in record] + ["    rec_parts(tr, res, st)"]
        mod.sites.append((defn.name, tuple(p.name for p in defn.params), tuple(types)))
    else:
        lines.append(f"    res = {ident}({''.join(a + ', ' for a in inner)}st, rs, tr)")
    lines.append("    return res")
    mod.chunks.append("\n".join(lines) + "\n")
    return f"{name}({''.join(c + ', ' for c in given)}st, rs, tr)", ret
