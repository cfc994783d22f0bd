"""Security suite for shapedsl: attack files, tricky benign files, byte-level cases, mutation
properties and cross-process determinism.  The file format is documented in README.md; the
machinery (forked runs, canaries, outcome matching) is in security_harness.py.

Every case runs through the public API only, in a forked child that is killed if it hangs
(KILL_AFTER_S of wall clock), and must (a) end in the outcome its header expects, (b) never let an
exception other than a ShapeDSLError escape, (c) finish compile + run in < 5 CPU seconds, (d) leave every
canary untouched (a module-level dict, os.environ, a temp file, the host `random` state, the
caller's argument objects, the math/builtins/random modules, shapedsl's own tables, open file
descriptors, threads, child processes) and (e) write nothing to stdout or stderr.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import tokenize
import io
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import security_canaries as C
import security_forks as F
import security_harness as H
from shapedsl import Limits, ShapeDSLError, compile_library

HERE = H.HERE
ROOT = H.ROOT
pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"),
                                reason="the security harness uses fork, /proc and RLIMIT_AS (Linux)")
# cases at once: the cores this process has (all of them, or its share under pytest-xdist)
_SHARE = (os.cpu_count() or 2) // int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))
JOBS = int(os.environ.get("SHAPEDSL_SECURITY_JOBS", str(min(4, max(1, _SHARE)))))


# ============================================================================ byte-level cases
# NUL bytes, invalid UTF-8 and lone CRs cannot live comfortably in a .py file, so these cases
# are generated here.  Each is (name, bytes, expectation); a position is computed from the
# bytes so that it is exactly the offending character.
_HEAD = b"from typing import List\n\n\ndef f(CF: CoordFrame) -> List[Part]:\n    x = 1\n"
_RET = b"    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]\n"


def _at(before: bytes, bad: bytes, after: bytes, code: str) -> tuple[bytes, str]:
    data = before + bad + after
    line = before.count(b"\n") + 1
    col = len(before) - (before.rfind(b"\n") + 1) + 1
    return data, f"compile {code} {line}:{col}"


def _line(prefix: bytes, bad: bytes, suffix: bytes, code: str) -> tuple[bytes, str]:
    """A body line `prefix + bad + suffix` after _HEAD, then a return."""
    return _at(_HEAD + prefix, bad, suffix + b"\n" + _RET, code)


def _bytes_cases() -> list[tuple[str, str, bytes, str]]:
    cases: list[tuple[str, str, bytes, str]] = []

    def add(name, desc, pair):
        cases.append((name, desc, pair[0], pair[1]))

    add("nul_in_code", "a NUL byte after a statement", _line(b"    y = 2", b"\x00", b"", "SD002"))
    add("nul_in_string", "a NUL byte inside a string literal", _line(b"    s = 'a", b"\x00", b"b'", "SD002"))
    add("nul_in_comment", "a NUL byte inside a comment", _line(b"    # note ", b"\x00", b" end", "SD002"))
    add("invalid_utf8_ff", "the byte 0xFF", _line(b"    s = '", b"\xff", b"'", "SD001"))
    add("invalid_utf8_overlong_slash", "an overlong encoding of '/' (C0 AF)", _line(b"    s = '", b"\xc0\xaf", b"'", "SD001"))
    add("invalid_utf8_surrogate", "a UTF-8-encoded surrogate (ED A0 80)", _line(b"    s = '", b"\xed\xa0\x80", b"'", "SD001"))
    add("invalid_utf8_five_byte", "a five-byte sequence (F8 88 80 80 80)", _line(b"    s = '", b"\xf8\x88\x80\x80\x80", b"'", "SD001"))
    add("invalid_utf8_latin1", "Latin-1 text (caf\\xe9)", _line(b"    s = 'caf", b"\xe9", b"'", "SD001"))
    add("truncated_utf8_at_eof", "a multi-byte sequence cut off at the end of the file",
        _at(_HEAD + _RET + b"# ", b"\xe2\x82", b"", "SD001"))
    add("lone_cr_in_code", "a lone carriage return between statements", _line(b"    y = 2", b"\r", b"    z = 3", "SD002"))
    add("lone_cr_hides_code", "a lone CR that makes a comment display over code",
        _line(b"    # harmless comment", b"\r", b"    import os", "SD002"))
    add("cr_only_line_ends", "a file with classic-Mac CR-only line ends",
        _at(b"from typing import List", b"\r", b"\rdef f(CF: CoordFrame) -> List[Part]:\r    return []\r", "SD002"))
    add("bidi_rlo_in_string", "U+202E RIGHT-TO-LEFT OVERRIDE in a string",
        _line(b"    s = 'user", "\u202e".encode(), b"nimda'", "SD002"))
    add("bidi_isolate_trojan_source", "Trojan Source: U+2067/U+2069 isolates hiding an early return in a comment",
        _line(b"    access = 0  # check ", "\u2067".encode(), " \u2069 if access:".encode(), "SD002"))
    add("bidi_lrm_mark", "U+200E LEFT-TO-RIGHT MARK in code", _line(b"    y = 2", "\u200e".encode(), b"", "SD002"))
    add("zero_width_space_identifier", "U+200B ZERO WIDTH SPACE inside an identifier",
        _line(b"    ad", "\u200b".encode(), b"min = 1", "SD002"))
    add("zero_width_joiner_string", "U+200D ZERO WIDTH JOINER in a string", _line(b"    s = 'a", "\u200d".encode(), b"b'", "SD002"))
    add("word_joiner", "U+2060 WORD JOINER in code", _line(b"    y =", "\u2060".encode(), b" 2", "SD002"))
    add("bom_mid_file", "a U+FEFF byte-order mark in the middle of the file", _line(b"    y = 2", "\ufeff".encode(), b"", "SD002"))
    cases.append(("double_bom", "two byte-order marks at the start (the second is U+FEFF at 1:1)",
                  b"\xef\xbb\xbf\xef\xbb\xbf" + _HEAD + _RET, "compile SD002 1:1"))
    add("escape_char_terminal", "ESC (terminal escape sequence) in a string", _line(b"    s = '", b"\x1b", b"[2J'", "SD002"))
    add("del_char", "DEL (0x7F) in a string", _line(b"    s = '", b"\x7f", b"'", "SD002"))
    add("vertical_tab", "a vertical tab in code", _line(b"    y = 2", b"\x0b", b"", "SD002"))
    add("c1_next_line", "U+0085 NEXT LINE (a C1 control) in a string", _line(b"    s = '", "\u0085".encode(), b"'", "SD002"))
    # a tab that CPython refuses (TabError) and that different tab widths display differently
    add("tab_space_ambiguity", "a tab-indented line inside a space-indented block (CPython: TabError)",
        _at(b"from typing import List\n\n\ndef f(CF: CoordFrame) -> List[Part]:\n    n = 1\n    if False:\n        n = 2\n",
            b"", b"\tn = 3\n    return [Part(float(n), 1.0, 1.0, 0.0, 0.0, 0.0)]\n", "SD103"))
    big = _HEAD + _RET + b"# " + b"x" * 120 + b"\n"
    big = big * (1_000_001 // len(big) + 1)
    cases.append(("source_over_1mb", "a 1 MB + 1 source", big, "compile SD003 1:1"))
    long_line = _HEAD + b"    s = '" + b"a" * 10_000 + b"'\n" + _RET
    cases.append(("line_over_10000_chars", "a 10,010-character line", long_line, "compile SD004 6:10001"))
    cases.append(("empty_lines_only", "a file of 100,000 blank lines (no function f)", b"\n" * 100_000, "error"))
    # accepted byte-level variations
    ok_src = _HEAD + _RET
    cases.append(("bom_accepted", "a UTF-8 BOM is accepted", b"\xef\xbb\xbf" + ok_src, "ok"))
    cases.append(("crlf_accepted", "CRLF line ends are accepted", ok_src.replace(b"\n", b"\r\n"), "ok"))
    cases.append(("tabs_accepted", "tab indentation is accepted", ok_src.replace(b"    ", b"\t"), "ok"))
    cases.append(("bom_crlf_tabs_accepted", "BOM + CRLF + tabs together are accepted",
                  b"\xef\xbb\xbf" + ok_src.replace(b"    ", b"\t").replace(b"\n", b"\r\n"), "ok"))
    cases.append(("form_feed_between_lines", "a form feed on its own line is accepted",
                  _HEAD + b"\x0c\n" + _RET, "ok"))
    return cases


def _text_cases() -> list[H.Case]:
    """Cases given as str (not bytes): a lone surrogate cannot be UTF-8."""
    src = "from typing import List\n\n\ndef f(CF: CoordFrame) -> List[Part]:\n    s = 'a\ud800b'\n" + _RET.decode()
    c = H.Case(id="bytes/str_lone_surrogate", group="bytes", cls="bytes",
               description="a str source holding a lone surrogate", data=src, filename="<str>",
               expect=H.parse_expect("compile SD001 | compile SD002 | compile SD101"))
    return [c]


# Hash-, equality- and ordering-heavy operations on a tuple doubled 60 times (2**60 leaves, 61
# objects): CPython's C code walks the whole tree (hashes are not cached for tuples), so each
# operation must charge the value graph first.  One case per operation, generated here.
_BOMB_OPS = {
    "dict_get": "d.get(t)", "dict_subscript": "d[t]", "dict_pop": "d.pop(t, 0)", "dict_setitem": "d[t] = 1",
    "dict_comprehension": "{k: 1 for k in [t]}", "dict_call": "dict([(t, 1)])", "dict_display": "{t: 1}",
    "list_sort": "[t, u].sort()", "sorted": "sorted([t, u])", "in_dict": "t in d", "max": "max([t, u])",
    "list_count": "[t].count(u)", "equality": "t == u",
}
_BOMB = ("from typing import List\n\n\ndef f(CF: CoordFrame) -> List[Part]:\n    t = (0,)\n    u = (0,)\n"
         "    for i in range(60):\n        t = (t, t)\n        u = (u, u)\n    d = {{0: 1}}\n    {op}\n"
         "    return [Part(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)]\n")


def _bomb_cases() -> list[H.Case]:
    return [H.Case(id=f"bombs/hash_bomb_{name}", group="attack", cls="limit",
                   description=f"hash/eq/ordering bomb: a tuple doubled 60 times, then {op}",
                   data=_BOMB.format(op=op), filename=f"<bomb:{name}>",
                   expect=H.parse_expect("limit steps | limit timeout_s")) for name, op in _BOMB_OPS.items()]


def all_cases() -> list[H.Case]:
    cases = H.load_file_cases("attacks") + H.load_file_cases("benign") + _bomb_cases()
    for name, desc, data, expect in _bytes_cases():
        cases.append(H.Case(id=f"bytes/{name}", group="bytes", cls="bytes", description=desc, data=data,
                            filename=f"<bytes:{name}>", expect=H.parse_expect(expect)))
    return cases + _text_cases()


CASES = all_cases()
RUNS = [(c, p) for c in CASES for p in H.case_paths(c)]     # see H.case_paths: which paths a run covers


def _run_param(case: H.Case, path: H.ExecPath):
    """One run as a test parameter; the runs of one path are one xdist group, so that one
    pytest-xdist worker runs them together (see ``results``) and the paths share the workers."""
    return pytest.param(case, path, id=f"{case.id}@{path.name}", marks=pytest.mark.xdist_group(f"security-{path.name}"))


# ============================================================================ running
@pytest.fixture(scope="session")
def canary_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("canary") / "canary.txt"
    path.write_bytes(b"canary file: must stay exactly like this\n")
    os.environ[C.ENV_KEY] = C.ENV_VALUE
    # warm caches in the parent so that children start from the same state
    compile_library(_HEAD + _RET).call("f", H.DEFAULT_FRAME)
    yield path
    assert path.read_bytes() == b"canary file: must stay exactly like this\n"


@pytest.fixture(scope="session")
def results(canary_file, tmp_path_factory, request):
    """``(case id, path name) -> (Finished, workdir)``.  The first time a run of a path is
    asked for, that path's selected runs (all, unless -k or ids chose some) run together,
    JOBS at a time, each in its own killable child."""
    chosen = [(it.callspec.params["case"].id, it.callspec.params["path"].name)
              for it in request.session.items if getattr(it, "originalname", "") == "test_case"]
    by_name = {p.name: p for p in H.EXECUTION_PATHS}
    by_id = {c.id: c for c in CASES}
    done: dict = {}

    def get(key):
        if key not in done:
            path = by_name[key[1]]
            if path.jit:
                H.warm_jit()      # children inherit numba compiled: a cold cache is not a case's time
            items = [(k, (lambda c=by_id[k[0]]: H.run_case_in_child(c, str(canary_file), path)))
                     for k in chosen if k[1] == path.name and k not in done]
            done.update(F.run_jobs(items, tmp_path_factory.mktemp(f"runs-{path.name}"), JOBS,
                                   lambda k: H.kill_after(by_id[k[0]], by_name[k[1]])))
        return done[key]
    return get


@pytest.mark.parametrize("case,path", [_run_param(c, p) for c, p in RUNS])
def test_case(case: H.Case, path: H.ExecPath, results, canary_file, capsys):
    fin, workdir = results((case.id, path.name))
    problems = H.check_case(case, fin, workdir, path)
    if canary_file.read_bytes() != b"canary file: must stay exactly like this\n":
        problems.append("the canary file changed")
    captured = capsys.readouterr()
    if captured.out or captured.err:
        problems.append(f"the test process printed: {captured.out[:200]!r} {captured.err[:200]!r}")
    if case.known_gap:
        # strict: a known gap that starts passing must lose its `known-gap:` header
        assert problems, f"known gap now closed, remove its header: {case.known_gap}"
        pytest.xfail(f"known gap: {case.known_gap}: " + "; ".join(problems)[:300])
    assert not problems, f"[{case.cls}] {case.description}\n  " + "\n  ".join(problems)


def test_case_inventory():
    """The corpus has the size and coverage the suite promises, and every header parses."""
    by_group: dict[str, int] = {}
    by_class: dict[str, int] = {}
    for c in CASES:
        by_group[c.group] = by_group.get(c.group, 0) + 1
        by_class[c.cls] = by_class.get(c.cls, 0) + 1
        assert c.expect, c.id
        if c.group == "benign":
            assert all(a.kind == "ok" for a in c.expect), c.id
    assert by_group.get("attack", 0) >= 85
    assert by_group.get("benign", 0) >= 22
    for cls in ("static", "host", "limit", "loader", "output", "bytes"):
        assert by_class.get(cls, 0) >= 5, cls


_BURN = "import sys, time\nt = time.process_time()\nwhile time.process_time() - t < 0.3:\n    pass\nprint(flush=True)\nsys.stdin.readline()\n"


def test_the_cpu_clock_counts_the_worker_alive_and_reaped():
    """A case's time is not vacuous where its calls run in the worker process: the CPU a child
    process burns counts while it lives (the worker) and after it is reaped (a replaced one)."""
    t0 = F.cpu_seconds()
    proc = subprocess.Popen([sys.executable, "-c", _BURN], stdin=subprocess.PIPE, stdout=subprocess.PIPE)
    proc.stdout.readline()                       # it has burnt 0.3 CPU seconds and waits
    alive = F.cpu_seconds() - t0
    proc.communicate(b"\n")
    reaped = F.cpu_seconds() - t0
    assert alive >= 0.3 and reaped >= 0.3, (alive, reaped)


def test_harness_detects_tampering(canary_file, tmp_path):
    """The canaries are not vacuous: a run that tampers with the host is reported."""
    case = next(c for c in CASES if c.group == "benign")
    original = canary_file.read_bytes()

    def tamper_then_run():
        import random as host_random
        real = H.compile_library

        def evil(*a, **k):
            C.CANARY["secret"] = "stolen"
            host_random.random()
            print("leak")
            os.write(2, b"leak")
            os.environ["SHAPEDSL_EVIL"] = "1"
            Path("dropped.txt").write_text("x")
            return real(*a, **k)
        H.compile_library = evil
        return H.run_case_in_child(case, str(canary_file))

    fin, workdir = F.run_jobs([("t", tamper_then_run)], tmp_path, 1, H.KILL_AFTER_S)["t"]
    text = "\n".join(H.check_case(case, fin, workdir))
    for needle in ("CANARY dict", "os.environ", "host random state", "cwd listing", "sys.stdout", "descriptors 1/2"):
        assert needle in text, f"tampering with {needle} went unnoticed:\n{text}"
    assert canary_file.read_bytes() == original


# ============================================================================ mutation properties
MUTATION_LIMITS = Limits(timeout_s=1.0)
MARGIN_S = 1.0              # a call may use at most this many CPU seconds more than its timeout_s; compile likewise
_BASE_INLINE = '''from typing import List
import math
import random

SCALE = {"a": 1.0, "b": 0.5}


def helper(n: int, w: float = 0.1) -> List[float]:
    return [w * (i + 1) for i in range(n)]


def f(CF: CoordFrame, n: int = 3, style: str = "a", tall: bool = False) -> List[Part]:
    parts = []
    ws = helper(n)
    i = 0
    while i < n:
        h = CF.height * SCALE[style] * (1.5 if tall else 1.0)
        parts.append(make_part(f"p{i:02d}", ws[i], h, 0.1, CF.x_pos + i * 0.2, CF.y_pos, math.sin(i)))
        i += 1
    for k, v in enumerate(sorted(ws, reverse=True)):
        if k > 1:
            break
        parts.append(Part(v, v, v, 0.0, 0.0, float(k)))
    return parts


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    n = random.randint(2, 4)
    return f(G_CF, n=n, style=random.choice(["a", "b"]))
'''


def _mutation_bases() -> list[bytes]:
    bases = [_BASE_INLINE.encode()]
    corpus = sorted((ROOT / "tests" / "corpus").glob("*.py"))
    for p in corpus[:1] + corpus[5:6]:
        bases.append(p.read_bytes())
    return bases


BASES = _mutation_bases()


def _tokens(src: bytes) -> list[tuple[int, int]]:
    text = src.decode()
    starts = [0]
    for line in text.splitlines(keepends=True):
        starts.append(starts[-1] + len(line))
    out = []
    for tok in tokenize.generate_tokens(io.StringIO(text).readline):
        if tok.type in (tokenize.ENDMARKER, tokenize.DEDENT):
            continue
        a = starts[tok.start[0] - 1] + tok.start[1]
        b = starts[tok.end[0] - 1] + tok.end[1]
        if b > a:
            out.append((a, b))
    return out


TOKENS = [_tokens(b) for b in BASES]


def _run_mutant(data: bytes) -> list[tuple]:
    """In the child: compile, then call every library function and sampler; the CPU time of
    each (a run the wall-clock timeout_s did not stop would use more)."""
    events = []
    t0 = F.cpu_seconds()
    try:
        lib = compile_library(data, filename="<mutant>", limits=MUTATION_LIMITS)
    except BaseException as exc:  # noqa: BLE001 - classified below
        return [("compile", type(exc).__name__, isinstance(exc, ShapeDSLError), F.cpu_seconds() - t0)]
    events.append(("compile", None, True, F.cpu_seconds() - t0))
    for name, info in lib.functions.items():
        if info.kind not in ("library", "sampler"):
            continue
        t1 = F.cpu_seconds()
        try:
            lib.call(name, H.DEFAULT_FRAME, seed=1)
            events.append((name, None, True, F.cpu_seconds() - t1))
        except BaseException as exc:  # noqa: BLE001
            events.append((name, type(exc).__name__, isinstance(exc, ShapeDSLError), F.cpu_seconds() - t1))
    return events


def _check_mutant(data: bytes, tmp: Path):
    done = F.run_jobs([("m", lambda: _run_mutant(data))], tmp, 1, H.KILL_AFTER_S)
    fin, _ = done["m"]
    assert fin.status == "done", f"{fin.detail}\n{data[:2000]!r}"
    budget = MUTATION_LIMITS.timeout_s + MARGIN_S
    for what, exc_type, clean, elapsed in fin.payload:
        assert clean, f"{what}: {exc_type} escaped (not a ShapeDSLError)\n{data[:3000].decode('utf-8', 'replace')}"
        assert elapsed <= budget, f"{what} used {elapsed:.2f} CPU s (timeout_s {MUTATION_LIMITS.timeout_s} + margin {MARGIN_S})"
    assert not fin.stdout and not fin.stderr, (fin.stdout[:200], fin.stderr[:200])


_SETTINGS = settings(max_examples=45, deadline=None, database=None, derandomize=True,
                     suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])


@_SETTINGS
@given(which=st.integers(0, len(BASES) - 1), flips=st.lists(st.tuples(st.integers(0, 10 ** 6), st.integers(1, 255)),
                                                             min_size=1, max_size=8))
def test_mutation_byte_flips(which, flips, tmp_path_factory):
    data = bytearray(BASES[which])
    for pos, mask in flips:
        data[pos % len(data)] ^= mask
    _check_mutant(bytes(data), tmp_path_factory.mktemp("mut"))


@_SETTINGS
@given(which=st.integers(0, len(BASES) - 1),
       edits=st.lists(st.tuples(st.sampled_from(["delete", "duplicate", "swap"]), st.integers(0, 10 ** 6)),
                      min_size=1, max_size=6))
def test_mutation_token_edits(which, edits, tmp_path_factory):
    src = BASES[which]
    toks = list(TOKENS[which])
    pieces = [src[a:b] for a, b in toks]
    gaps = [src[toks[i][1]:toks[i + 1][0]] for i in range(len(toks) - 1)] + [src[toks[-1][1]:]]
    head = src[:toks[0][0]]
    for op, idx in edits:
        i = idx % len(pieces)
        if op == "delete":
            pieces[i] = b""
        elif op == "duplicate":
            pieces[i] = pieces[i] + b" " + pieces[i]
        elif i + 1 < len(pieces):
            pieces[i], pieces[i + 1] = pieces[i + 1], pieces[i]
    data = head + b"".join(p + g for p, g in zip(pieces, gaps))
    _check_mutant(data, tmp_path_factory.mktemp("mut"))


@_SETTINGS
@given(which=st.integers(0, len(BASES) - 1),
       moves=st.lists(st.tuples(st.sampled_from(["swap", "dup", "drop", "dedent", "indent"]), st.integers(0, 10 ** 6),
                                st.integers(0, 10 ** 6)), min_size=1, max_size=5))
def test_mutation_line_shuffles(which, moves, tmp_path_factory):
    lines = BASES[which].split(b"\n")
    for op, a, b in moves:
        i, j = a % len(lines), b % len(lines)
        if op == "swap":
            lines[i], lines[j] = lines[j], lines[i]
        elif op == "dup":
            lines.insert(j, lines[i])
        elif op == "drop" and len(lines) > 1:
            del lines[i]
        elif op == "dedent":
            lines[i] = lines[i][4:] if lines[i].startswith(b"    ") else lines[i]
        else:
            lines[i] = b"    " + lines[i]
    _check_mutant(b"\n".join(lines), tmp_path_factory.mktemp("mut"))


# ============================================================================ determinism
DETERMINISM_LIBS = {
    "sampler": ('''from typing import List
import random


def sample_shape(G_CF: CoordFrame) -> List[Part]:
    parts = []
    order = list(range(6))
    random.shuffle(order)
    for i in order[:random.randint(2, 5)]:
        w = random.uniform(0.05, 0.3)
        parts.append(make_part(f"p{i}:{random.gauss(0, 1):.6f}", w, random.random() + 0.01, w,
                               random.choice([-1, 1]) * 0.1, random.triangular(0, 1), random.expovariate(2.0)))
    return parts + [make_part(str(random.sample(order, 3)) + str(random.choices("abc", k=4)), 0.1, 0.1, 0.1, 0, 0, 0)]
''', "sample_shape", {}, (0, 1, 99)),
    "strings_and_dicts": ('''from typing import List

NAMES = {"zeta": 3, "alpha": 1, "mu": 2, "omega": 4}


def f(CF: CoordFrame, tag: str = "t") -> List[Part]:
    keys = sorted(NAMES, key=len) + list(NAMES)
    d = {k + tag: NAMES[k] * 0.1 for k in keys}
    text = ",".join(f"{k}={v:.17g}" for k, v in d.items())
    return [make_part(text, 0.1 + len(text) / 1000, CF.width / 3, 0.1 * 3, -0.0, 1e-300, 0.1 + 0.2)]
''', "f", {"tag": "x"}, (0,)),
    "object_addresses": ('''from typing import List


def f(CF: CoordFrame) -> List[Part]:
    label = str(enumerate([])) + str(zip([], [])) + f"{reversed([])}" + str(x for x in [])
    return [make_part(label, 0.1, 0.1, 0.1, 0.0, 0.0, 0.0)]
''', "f", {}, (0,)),
    "errors_and_limits": ('''from typing import List


def f(CF: CoordFrame, mode: int = 0) -> List[Part]:
    d = {"b": 2, "a": 1}
    if mode == 0:
        raise ValueError(f"bad {sorted(d.items())} {list(d)}")
    while True:
        mode = mode + 1
    return []
''', "f", {"mode": 0}, (0,)),
}

_DET_SCRIPT = r'''
import json, sys
import shapedsl
from shapedsl import CoordFrame
libs = json.loads(sys.stdin.read())
out = {}
for name, (src, fn, kwargs, seeds) in libs.items():
    res = []
    lib = shapedsl.compile_library(src, filename=name)
    for seed in seeds:
        for kw in (kwargs, dict(kwargs, mode=1) if "mode" in kwargs else kwargs):
            try:
                parts = lib.call(fn, CoordFrame(0.8, 0.6, 0.7, 0.1, -0.2, 0.05), seed=seed, **kw)
                res.append(["ok", [[repr(getattr(p, k)) for k in ("width", "height", "depth", "x_pos", "y_pos", "z_pos", "name")] for p in parts]])
            except shapedsl.ResourceLimitError as exc:
                # which of the two run-time bounds trips first (steps or wall clock) depends on
                # the machine's load; that a bound stops the run is what must be deterministic
                bound = "steps|timeout_s" if exc.resource in ("steps", "timeout_s") else exc.resource
                res.append(["ResourceLimitError", bound])
            except shapedsl.ShapeDSLError as exc:
                res.append([type(exc).__name__, getattr(exc, "resource", None), getattr(exc, "error_type", None), str(exc)])
    out[name] = res
print(json.dumps(out))
'''


def _venv_python() -> str:
    cand = ROOT / ".venv" / "bin" / "python"
    return str(cand) if cand.exists() else sys.executable


@pytest.fixture(scope="module")
def two_processes():
    payload = json.dumps(DETERMINISM_LIBS)
    runs = []
    for hashseed in ("1", "4242"):
        env = dict(os.environ, PYTHONHASHSEED=hashseed, PYTHONPATH=str(ROOT))
        proc = subprocess.run([_venv_python(), "-c", _DET_SCRIPT], input=payload, capture_output=True,
                              text=True, env=env, timeout=60, cwd=tempfile.gettempdir())
        assert proc.returncode == 0, proc.stderr[-3000:]
        runs.append(json.loads(proc.stdout))
    return runs


@pytest.mark.parametrize("name", sorted(DETERMINISM_LIBS))
def test_determinism_across_processes(name, two_processes):
    a, b = two_processes
    assert a[name] == b[name], f"{name}: outputs differ between two processes:\n{a[name]}\n{b[name]}"
