"""Stage 2: lark parse tree → IR, in one visitor (statements here, expressions in lower_expr).

Each grammar rule the language accepts has a handler (``_e_<rule>`` for expressions,
``_s_<rule>`` for statements).  A rule without a handler, or a construct outside the subset,
is reported as ``unsupported: X`` at its exact position.  The visitor also resolves every name
to its scope (local at some depth, module global, built-in), so nothing downstream has to
re-implement Python's scoping rules, and folds constant arithmetic with the shared op table.
"""
from __future__ import annotations

from typing import Callable, Iterable, Optional

from lark import Token, Tree

from shapedsl.frontend import names as B
from shapedsl import ir
from shapedsl.diagnostics import CompileError, Diagnostic, Span, error
from shapedsl.ir import Scope, T
from shapedsl.limits import DEFAULT_LIMITS, Limits
from shapedsl.frontend.lower_expr import (
    _ANNOTATION_TYPES, _UNSUPPORTED, PREAMBLE_NAMES, ExprLowerer, _Fatal, _Scope, _no_commas, _target_names,
    span_of)
from shapedsl.frontend import preamble
from shapedsl.ops import BINARY_SYMBOLS
from shapedsl.frontend.parse import normalize_name
from shapedsl.frontend.strings import decode_plain, split_prefix

__all__ = ["Lowerer", "lower_module", "span_of", "_Fatal", "_Scope", "blocks_loading", "function_kind"]

# Errors that `check` reports but that never stop a file from loading, running or validating:
# CPython raises the first three only when the line runs (NameError, TypeError; the interpreter
# raises them at the same point), and a doc-string never changes what the code does.
CHECK_ONLY_CODES = frozenset({"SD301", "SD302", "SD303", "SD401", "SD402", "SD403", "SD404", "SD405", "SD406"})
# Errors that reject one library function (the interface contract, shapedsl.analysis.contract): the
# function is not callable as a library function; the rest of the file loads, runs, validates.
FUNCTION_CODES = frozenset({"SD701", "SD702", "SD703", "SD704", "SD705", "SD706", "SD707", "SD708", "SD709"})
LIBRARY_RETURNS = frozenset({"List[Part]", "list[Part]", "list", "List", "typing.List[Part]"})


def blocks_loading(d: Diagnostic) -> bool:
    """Whether a diagnostic stops ``load_library``/``run``/``validate`` (not only ``check``)."""
    return d.is_error and d.code not in CHECK_ONLY_CODES and d.code not in FUNCTION_CODES


def function_kind(name: str, params: tuple, returns: Optional[str], doc: Optional[str], top_level: bool) -> str:
    """What a def is, decided once here (the loader, the interpreter's part attribution, check
    and validation all read ``FunctionDef.kind``): "sampler" (``sample_shape``), "program",
    "library" (a public top-level def whose first parameter is a ``CoordFrame`` and which returns
    ``List[Part]`` or is unannotated, or one whose doc-string has ``Valid options:``), or "helper"."""
    if not top_level or name.startswith("_"):
        return "helper"
    if name in ("sample_shape", "program"):
        return "sampler" if name == "sample_shape" else "program"
    ret = (returns or "").replace(" ", "")
    if params and params[0].type is T.FRAME and (not ret or ret in LIBRARY_RETURNS):
        return "library"
    if doc and "valid options" in doc.lower() and params:
        return "library"
    return "helper"


class Lowerer(ExprLowerer):
    """Lowers one file.  ``externals`` maps names imported from a library to their kind."""

    def __init__(self, filename: str, source: str, limits: Limits = DEFAULT_LIMITS,
                 resolve_import: Callable[[str, Span], Optional[set[str]]] | None = None):
        self.filename = filename
        self.source = source
        self.limits = limits
        self.resolve_import = resolve_import
        self.diags: list[Diagnostic] = []
        self.globals: set[str] = set()
        self.signatures: dict[str, tuple[list[str], int]] = {}   # name -> (params, n_required)
        self.calls: dict[str, set[tuple[str, Span]]] = {}        # call graph for recursion checks
        self.scopes: list[_Scope] = []
        self.offset: tuple[int, int] | None = None
        self.loop_depth = 0
        self.prelude = False          # lowering stdlib/prelude.py itself
        self._negating = False
        self._attribute_base = False   # lowering the `m` of `m.attr` (a module may stand there)
        self.current_fn: str = ""
        self.imports: list[tuple[str, str, Optional[str]]] = []   # (bound name, module, attribute)
        self.facades: dict[str, str] = {}                        # bound name -> "math" | "random"
        self.undefined: set[str] = set()

    # ------------------------------------------------------------ module
    def module(self, tree: Tree) -> ir.Module:
        stmts = list(_flatten(tree.children))
        lib_imports = []
        self._prepass(stmts)
        read = _global_reads(stmts)
        functions: dict[str, ir.FunctionDef] = {}
        constants: list[ir.Assign] = []
        for idx, st in enumerate(stmts):
            try:
                kind = st.data
                if kind == "expr_stmt" and idx == 0 and _is_string(st):
                    continue  # module doc-string
                if kind in ("import_name", "import_from"):
                    self._import(st, lib_imports, in_function=False)
                elif kind == "funcdef":
                    name = self.name_of(st.children[0])
                    if name in ("make_part", "group_parts") and not self.prelude:
                        self._copied_preamble(st, name, f"re-declared default op '{name}' ignored; the built-in one is used")
                        continue
                    if name in functions:
                        self.warn("SD305", st.children[0], f"function '{name}' is defined again; the later definition wins")
                    functions[name] = self.funcdef(st, qual=name)
                elif kind == "classdef":
                    cname = str(st.children[0])
                    if cname in PREAMBLE_NAMES:
                        self._copied_preamble(st, cname, f"copied preamble 'class {cname}' ignored; the built-in one is used")
                    else:
                        raise self.unsupported(st, "class definition", "write helper functions instead of classes")
                elif kind in ("assign", "annassign") and (not self._calls_user(st) or self._is_read(st, read)):
                    # a call of a user function defines a constant when something reads the
                    # name (``BASE = _h(0.3)``); otherwise it is an example call, not run
                    constants.extend(self._module_assign(st))
                elif kind in ("assign", "annassign", "expr_stmt", "if_stmt", "for_stmt", "while_stmt", "augassign"):
                    if kind == "expr_stmt" and _is_string(st):
                        continue
                    self.warn("SD208", st, "module-level statement is not run (example call or script code)")
                    self._scan_unrun(st)
                elif kind == "pass_stmt":
                    continue
                else:
                    raise self.unsupported(st, _UNSUPPORTED.get(kind) or f"{kind.replace('_', ' ')} at module level")
            except _Fatal:
                continue
        self._check_recursion()
        return ir.Module(self.filename, self.source, functions, tuple(constants),
                         tuple(self.imports), tuple(lib_imports))

    def _copied_preamble(self, st, name: str, skipped: str) -> None:
        """A copy of a default op is skipped (SD207) only if it is the documented one; one that
        differs would make CPython's result differ from the built-in's: an error (SD212)."""
        self._scan_unrun(st)
        lines = self.source.split("\n")[st.meta.line - 1: st.meta.end_line]
        while len(lines) > 1 and not lines[-1][:1].isspace():     # the next statement's first line
            lines.pop()
        diff = preamble.difference(name, "\n".join(lines))
        if diff is None:
            self.warn("SD207", st.children[0], skipped)
            return
        got, want = diff
        self.diags.append(error(
            "SD212", self.span(st.children[0]),
            f"copied '{name}' is not the documented default op: it has `{got or '(nothing)'}` where the "
            f"documented one has `{want or '(nothing)'}`",
            "delete the copy (the default ops are always in scope) or copy it exactly (docs/language.md)"))

    _UNRUN_DUNDERS = frozenset({"__init__", "__repr__", "__str__", "__eq__", "__name__", "__main__"})

    def _scan_unrun(self, tree) -> None:
        """Code shapedsl tolerates but never runs (copied preambles, example calls, annotations)
        must still be harmless if CPython ran it: no other dunder names, no other imports."""
        for sub in tree.iter_subtrees():
            if sub.data in ("import_name", "import_from"):
                mods = [".".join(str(t) for t in dn.children[0].children) if sub.data == "import_name"
                        else ".".join(str(t) for t in sub.children[0].children)
                        for dn in (sub.children if sub.data == "import_name" else [sub])]
                bad = [m for m in mods if m not in B.IMPORTABLE]
                if bad:
                    self.diags.append(error("SD201", self.span(sub), f"'import {bad[0]}' is not allowed",
                                            "even in code that shapedsl does not run"))
        for tok in tree.scan_values(lambda v: isinstance(v, Token) and v.type == "NAME"):
            name = normalize_name(str(tok))
            if name.startswith("__") and name not in self._UNRUN_DUNDERS:
                self.diags.append(error("SD202", self.span(tok), f"dunder name '{name}' is not allowed",
                                        "even in code that shapedsl does not run"))

    def _annotation(self, node) -> Optional[str]:
        if node is None:
            return None
        for sub in node.iter_subtrees():
            if sub.data in ("funccall", "lambdef", "walrus"):
                raise self.unsupported(sub, "a call in an annotation", "annotations are type names")
        self._scan_unrun(node)
        return self._text(node)

    def _prepass(self, stmts) -> None:
        for st in stmts:
            if st.data == "funcdef":
                name = normalize_name(str(st.children[0]))
                self.globals.add(name)
                params = st.children[1]
                names, required = [], 0
                for p in (params.children if params is not None else []):
                    if isinstance(p, Tree) and p.data == "paramvalue":
                        names.append(normalize_name(str(p.children[0])))
                        required += p.children[2] is None
                    else:
                        names = None
                        break
                if names is not None:
                    self.signatures[name] = (names, required)
            elif st.data in ("assign", "annassign"):
                for target in (st.children[:-1] if st.data == "assign" else st.children[:1]):
                    for tok in _target_names(target):
                        self.globals.add(normalize_name(str(tok)))
            elif st.data == "import_name":
                for dn in st.children:
                    module = str(dn.children[0].children[0])
                    if module in B.MODULE_MEMBERS and len(dn.children[0].children) == 1:
                        bound = str(dn.children[1] or module)
                        self.globals.add(bound)
                        self.facades[bound] = module

    @staticmethod
    def _is_read(st, read: dict) -> bool:
        targets = st.children[:-1] if st.data == "assign" else st.children[:1]
        names = {normalize_name(str(t)) for target in targets for t in _target_names(target)}
        return any(read.get(n, set()) - {id(st)} for n in names)

    def _calls_user(self, st) -> bool:
        value = st.children[-1] if st.data == "assign" else st.children[2]
        if value is None:
            return False
        for node in value.iter_subtrees():
            if node.data == "funccall" and isinstance(node.children[0], Tree) and node.children[0].data == "var":
                name = str(node.children[0].children[0])
                if name in self.signatures or name in ("make_part", "group_parts"):
                    return True
        return False

    def _import(self, st, lib_imports: list, in_function: bool) -> None:
        where = " inside a function" if in_function else ""
        if st.data == "import_name":
            for dn in st.children:
                dotted = ".".join(str(t) for t in dn.children[0].children)
                if dotted == "typing":
                    continue
                if dotted not in B.MODULE_MEMBERS:
                    raise self.err("SD201", st, f"'import {dotted}' is not allowed{where}",
                                   "only typing, math and random can be imported")
                bound = self.name_of(dn.children[1]) if dn.children[1] is not None else dotted
                self.imports.append((bound, dotted, None))
                self.facades[bound] = dotted
                self.globals.add(bound)
            return
        module = ".".join(str(t) for t in st.children[0].children)
        names = _import_from_names(st)
        if module == "typing":
            return
        if module in B.MODULE_MEMBERS:
            members = B.MODULE_MEMBERS[module]
            for tok in names:
                if str(tok) == "*":
                    raise self.err("SD201", st, f"'from {module} import *' is not allowed", "import the names you use")
            for ian in st.children[1].children:
                base = str(ian.children[0])
                if module == "random" and base in B.FORBIDDEN_RANDOM:
                    raise self.err("SD203", ian, f"'random.{base}' is not allowed ({B.FORBIDDEN_RANDOM[base]})")
                if base not in members:
                    raise self.err("SD204", ian, f"'{module}.{base}' is not available")
                bound = self.name_of(ian.children[1]) if ian.children[1] is not None else base
                self.imports.append((bound, module, base))
                self.globals.add(bound)
            return
        if in_function:
            raise self.err("SD201", st, f"'from {module} import ...' is not allowed{where}")
        if module in ("library", "interface") and self.resolve_import is not None:
            exported = self.resolve_import(module, self.span(st))
            if exported is None:
                raise _Fatal()
            star = any(str(t) == "*" for t in names)
            chosen = tuple(sorted(n for n in exported if not n.startswith("_"))) if star else tuple(str(t) for t in names)
            for n in chosen:
                if n not in exported:
                    raise self.err("SD602", st, f"'{n}' is not defined in {module}.py")
            self.globals.update(chosen)
            if isinstance(exported, dict):   # name -> (parameters, n_required) of its functions
                for n in chosen:
                    if exported[n] is not None:
                        self.signatures[n] = exported[n]
            lib_imports.append((module, chosen, self.span(st)))
            return
        raise self.err("SD201", st, f"'from {module} import ...' is not allowed",
                       "only typing, math and random can be imported" +
                       (" (and `library` in program files)" if self.resolve_import is None else ""))

    def _module_assign(self, st) -> list[ir.Assign]:
        stmt = self._s_assign(st) if st.data == "assign" else self._s_annassign(st)
        return [stmt] if isinstance(stmt, ir.Assign) else []

    # ------------------------------------------------------------ functions
    def funcdef(self, st: Tree, qual: str) -> ir.FunctionDef:
        name_tok, params_tree, ret, body = st.children
        name = self.name_of(name_tok)
        params: list[ir.Param] = []
        seen: set[str] = set()
        items = params_tree.children if params_tree is not None else []
        if len(items) > self.limits.max_params:
            raise self.err("SD209", params_tree, f"more than {self.limits.max_params} parameters")
        for p in items:
            if not isinstance(p, Tree) or p.data != "paramvalue":
                raise self.unsupported(p, {"starparam": "*args parameter", "kwparam": "**kwargs parameter",
                                           "bare_star": "keyword-only marker '*'", "slash": "positional-only marker '/'"}
                                       .get(getattr(p, "data", ""), "parameter"))
            ptok, ann, default = p.children
            pname = self.name_of(ptok)
            if pname in seen:
                raise self.err("SD306", ptok, f"duplicate parameter '{pname}'")
            if default is None and params and params[-1].default is not None:
                raise self.err("SD101", ptok, "parameter without a default follows a parameter with a default")
            seen.add(pname)
            ann_text = self._annotation(ann)
            try:
                default_ir = self.expr(default) if default is not None else None
            except _Fatal:      # reported; the function must not vanish (see ir.UNKNOWN_DEFAULT)
                default_ir = ir.Const(ir.UNKNOWN_DEFAULT, self.span(default))
            params.append(ir.Param(pname, ann_text, _annotation_type(ann_text), default_ir, self.span(ptok)))
        stmts = list(_flatten(body.children)) if body.data == "suite" else [body]
        doc, doc_line = None, 0
        if stmts and _is_string(stmts[0]):
            tok = _string_tree(stmts[0]).children[0].children[0]
            try:
                doc = decode_plain(str(tok)) if "f" not in split_prefix(str(tok))[0] else None
            except (ValueError, SyntaxError):
                doc = None
            doc_line = tok.line
        local_names = {p.name for p in params} | _assigned_names(stmts)
        scope = _Scope(local_names, True, qualname=qual)
        for st_ in stmts:
            if st_.data == "funcdef":
                scope.defs[normalize_name(str(st_.children[0]))] = f"{qual}.{normalize_name(str(st_.children[0]))}"
        outer_fn, outer_loop = self.current_fn, self.loop_depth
        self.current_fn, self.loop_depth = qual, 0
        self.scopes.append(scope)
        try:
            body_ir = self.block(stmts)
        finally:
            self.scopes.pop()
            self.current_fn, self.loop_depth = outer_fn, outer_loop
        returns = self._annotation(ret)
        kind = function_kind(name, tuple(params), returns, doc, top_level=qual == name)
        return ir.FunctionDef(name, tuple(params), returns, body_ir, doc, frozenset(local_names), self.span(st),
                              self.span(name_tok), doc_line, kind)

    def _text(self, node) -> str:
        sp = span_of(node, self.filename)
        lines = self.source.split("\n")
        if sp.line == sp.end_line:
            return lines[sp.line - 1][sp.col - 1: sp.end_col - 1]
        return " ".join(l.strip() for l in lines[sp.line - 1: sp.end_line])

    def _check_recursion(self) -> None:
        graph = {k: {c for c, _ in v} for k, v in self.calls.items()}
        reported: set[str] = set()
        for start in graph:
            stack, seen = [start], set()
            while stack:
                node = stack.pop()
                for nxt in graph.get(node, ()):
                    if nxt == start and start not in reported:
                        reported.add(start)
                        site = next(s for c, s in sorted(self.calls[node], key=lambda x: (x[1].line, x[1].col)) if c == start)
                        self.diags.append(error("SD206", site, f"recursion: '{start.split('.')[-1]}' calls itself"
                                                + (f" through '{node.split('.')[-1]}'" if node != start else ""),
                                                "rewrite the recursion as a loop"))
                    elif nxt not in seen:
                        seen.add(nxt)
                        stack.append(nxt)

    # ------------------------------------------------------------ statements
    def block(self, stmts: Iterable[Tree]) -> tuple:
        out = []
        for st in stmts:
            try:
                lowered = self.stmt(st)
            except _Fatal:
                continue
            if lowered is not None:
                out.append(lowered)
        return tuple(out)

    def suite(self, node) -> tuple:
        return self.block(_flatten(node.children) if node.data == "suite" else [node])

    def stmt(self, st: Tree):
        handler = getattr(self, f"_s_{st.data}", None)
        if handler is None:
            raise self.unsupported(st)
        return handler(st)

    def _s_expr_stmt(self, st):
        value = st.children[0]
        if _is_string(st):
            return None  # a doc-string-like string statement does nothing
        if isinstance(value, Tree) and value.data == "testlist_star_expr" and len(_no_commas(value.children)) == 1 \
                and isinstance(value.children[0], Tree) and value.children[0].data == "ellipsis":
            return ir.Pass(self.span(st))
        return ir.ExprStmt(self.testlist(value), self.span(st))

    def _s_assign(self, st):
        *targets, value = st.children
        return ir.Assign(tuple(self.target(t) for t in targets), self.testlist(value), self.span(st))

    def _s_annassign(self, st):
        target, ann, value = st.children
        self._annotation(ann)
        tgt = self.target(target)
        if not isinstance(tgt, ir.Name):
            raise self.unsupported(target, "annotated assignment to a non-name")
        if value is None:
            return None
        return ir.Assign((tgt,), self.expr(value), self.span(st))

    def _s_augassign(self, st):
        target, op_tok, value = st.children
        sym = str(op_tok.children[0])[:-1]
        if sym not in BINARY_SYMBOLS:
            raise self.unsupported(op_tok, f"operator '{sym}='")
        tgt = self.target(target)
        if isinstance(tgt, ir.TupleTarget):
            raise self.err("SD101", target, "illegal expression for augmented assignment")
        return ir.AugAssign(tgt, BINARY_SYMBOLS[sym], self.testlist(value), self.span(st))

    def _s_pass_stmt(self, st):
        return ir.Pass(self.span(st))

    def _s_break_stmt(self, st):
        if not self.loop_depth:
            raise self.err("SD101", st, "'break' outside loop")
        return ir.Break(self.span(st))

    def _s_continue_stmt(self, st):
        if not self.loop_depth:
            raise self.err("SD101", st, "'continue' not properly in loop")
        return ir.Continue(self.span(st))

    def _s_return_stmt(self, st):
        value = st.children[0]
        return ir.Return(self.testlist(value) if value is not None else None, self.span(st))

    def _s_assert_stmt(self, st):
        test, msg = st.children
        return ir.Assert(self.expr(test), self.expr(msg) if msg is not None else None, self.span(st))

    def _s_raise_stmt(self, st):
        exc, cause = st.children
        if exc is None:
            raise self.unsupported(st, "bare 'raise'")
        if cause is not None:
            raise self.unsupported(cause, "'raise ... from ...'")
        if isinstance(exc, Tree) and exc.data == "var":
            cls, args = str(exc.children[0]), ()
        elif isinstance(exc, Tree) and exc.data == "funccall" and isinstance(exc.children[0], Tree) \
                and exc.children[0].data == "var":
            cls = str(exc.children[0].children[0])
            arg_list = exc.children[1].children if exc.children[1] is not None else []
            if any(isinstance(a, Tree) and a.data in ("kwarg", "starargs", "kwargs", "genexp") for a in arg_list):
                raise self.unsupported(exc, "keyword or starred arguments to an exception")
            args = tuple(self.expr(a) for a in arg_list)
        else:
            raise self.unsupported(exc, "raise of something other than a built-in exception class")
        if cls not in B.EXCEPTIONS:
            raise self.err("SD200", exc, f"unsupported: raise {cls}",
                           "raise a built-in exception class such as ValueError")
        return ir.Raise(cls, args, self.span(st))

    def _s_if_stmt(self, st):
        test, body, *elifs, orelse = st.children
        tail = self.suite(orelse) if orelse is not None else ()
        for clause in reversed(elifs):
            etest, ebody = clause.children
            tail = (ir.If(self.expr(etest), self.suite(ebody), tail, self.span(clause)),)
        return ir.If(self.expr(test), self.suite(body), tail, self.span(st))

    def _s_for_stmt(self, st):
        target, iterable, body, orelse = st.children
        tgt, it = self.target(target), self.testlist(iterable)
        self.loop_depth += 1
        try:
            body_ir = self.suite(body)
        finally:
            self.loop_depth -= 1
        return ir.For(tgt, it, body_ir, self.suite(orelse) if orelse is not None else (), self.span(st))

    def _s_while_stmt(self, st):
        test, body, orelse = st.children
        test_ir = self.expr(test)
        self.loop_depth += 1
        try:
            body_ir = self.suite(body)
        finally:
            self.loop_depth -= 1
        return ir.While(test_ir, body_ir, self.suite(orelse) if orelse is not None else (), self.span(st))

    def _s_funcdef(self, st):
        if not self.scopes:
            raise self.unsupported(st, "function definition here")
        name = self.name_of(st.children[0])
        return self.funcdef(st, qual=f"{self.scopes[-1].qualname}.{name}")

    def _s_import_name(self, st):
        # `import math` inside a function binds the same read-only facade as at module level
        self._import(st, [], in_function=True)
        return ir.Pass(self.span(st))

    _s_import_from = _s_import_name

    def _s_simple_stmt(self, st):  # `a; b` on one line
        return ir.If(ir.Const(True, self.span(st)), self.block(st.children), (), self.span(st))

    # ------------------------------------------------------------ targets
    def target(self, node):
        if isinstance(node, Tree) and node.data in ("testlist_star_expr", "exprlist", "testlist"):
            items = _no_commas(node.children)
            if len(items) == 1 and len(items) == len(node.children):
                return self.target(items[0])
            return ir.TupleTarget(tuple(self.target(i) for i in items), self.span(node))
        if isinstance(node, Tree) and node.data in ("tuple", "list"):
            return ir.TupleTarget(tuple(self.target(i) for i in _no_commas(node.children)), self.span(node))
        if isinstance(node, Tree) and node.data == "var":
            name = self.name_of(node.children[0])
            if name in ("True", "False", "None"):
                raise self.err("SD101", node, f"cannot assign to {name}")
            return ir.Name(name, self.span(node), Scope.LOCAL if self.scopes else Scope.GLOBAL, 0)
        if isinstance(node, Tree) and node.data == "getitem":
            sub = self.expr(node)
            return sub
        if isinstance(node, Tree) and node.data == "getattr":
            raise self.err("SD205", node, f"assignment to attribute '{node.children[1]}' is not allowed",
                           "frames and parts are read-only: build a new one instead")
        if isinstance(node, Tree) and node.data == "star_expr":
            raise self.unsupported(node, "starred assignment target")
        raise self.err("SD101", node, "cannot assign to this expression")

# ---------------------------------------------------------------- tree utilities
def _flatten(children):
    for c in children:
        if isinstance(c, Tree):
            if c.data == "simple_stmt":
                yield from _flatten(c.children)
            else:
                yield c


def _string_tree(st):
    if not isinstance(st, Tree) or st.data != "expr_stmt":
        return None
    v = st.children[0]
    if isinstance(v, Tree) and v.data == "testlist_star_expr" and len(v.children) == 1:
        v = v.children[0]
    return v if isinstance(v, Tree) and v.data == "strings" else None


def _is_string(st) -> bool:
    return _string_tree(st) is not None


def _import_from_names(st) -> list[Token]:
    what = st.children[1]
    if isinstance(what, Tree) and what.data == "import_star":
        return [Token("NAME", "*", line=what.meta.line, column=what.meta.column)]
    return [ian.children[1] or ian.children[0] for ian in what.children]


def _assigned_names(stmts) -> set[str]:
    """Names bound anywhere in a function body (not inside nested defs or comprehensions)."""
    names: set[str] = set()
    stack = list(stmts)
    while stack:
        st = stack.pop()
        if not isinstance(st, Tree):
            continue
        kind = st.data
        if kind == "assign":
            for t in st.children[:-1]:
                names |= {normalize_name(str(x)) for x in _target_names(t)}
        elif kind in ("annassign", "augassign"):
            names |= {normalize_name(str(x)) for x in _target_names(st.children[0])}
        elif kind == "for_stmt":
            names |= {normalize_name(str(x)) for x in _target_names(st.children[0])}
            stack.extend(c for c in st.children[2:] if c is not None)
        elif kind == "funcdef":
            names.add(normalize_name(str(st.children[0])))
        elif kind in ("if_stmt", "while_stmt", "elif_clause", "suite", "simple_stmt", "try_stmt",
                      "except_clause", "with_stmt"):
            stack.extend(c for c in st.children if isinstance(c, Tree))
    return names


def _annotation_type(text: Optional[str]) -> T:
    if not text:
        return T.ANY
    base = text.split("[")[0].strip().strip("'\"")
    return _ANNOTATION_TYPES.get(base, T.ANY)


def lower_module(tree: Tree, filename: str, source: str, limits: Limits = DEFAULT_LIMITS,
                 resolve_import=None) -> tuple[ir.Module, list[Diagnostic]]:
    low = Lowerer(filename, source, limits, resolve_import)
    try:
        module = low.module(tree)
    except RecursionError:
        raise CompileError.from_diagnostics([error("SD005", Span.unknown(filename), "nesting too deep")])
    return module, low.diags


def _var_names(tree) -> set[str]:
    return {normalize_name(str(v.children[0])) for v in tree.iter_subtrees() if v.data == "var"}


def _bound_in(fn: Tree) -> set[str]:
    """Names a function (or a function nested in it) binds: its locals in CPython's rule."""
    out: set[str] = set()
    for sub in fn.iter_subtrees():
        if sub.data == "assign":
            targets = sub.children[:-1]
        elif sub.data in ("annassign", "augassign", "for_stmt", "comp_for"):
            targets = sub.children[:1]
        elif sub.data == "paramvalue":
            out.add(normalize_name(str(sub.children[0])))
            continue
        elif sub.data == "funcdef" and sub is not fn:
            out.add(normalize_name(str(sub.children[0])))
            continue
        else:
            continue
        out |= {normalize_name(str(t)) for target in targets if isinstance(target, Tree)
                for t in _target_names(target)}
    return out


def _global_reads(stmts) -> dict[str, set[int]]:
    """Module names read as globals -> the statements (ids) reading them: function bodies (names
    they do not bind) and module-level assignments' values."""
    reads: dict[str, set[int]] = {}
    for st in stmts:
        if not isinstance(st, Tree):
            continue
        if st.data == "funcdef":
            names = _var_names(st) - _bound_in(st)
        elif st.data in ("assign", "annassign"):
            value = st.children[-1] if st.data == "assign" else st.children[2]
            names = _var_names(value) if isinstance(value, Tree) else set()
        else:
            continue
        for n in names:
            reads.setdefault(n, set()).add(id(st))
    return reads
