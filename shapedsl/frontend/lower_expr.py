"""Stage 2, expressions: the half of the lark-tree → IR visitor that lowers expressions.

``ExprLowerer`` holds the shared helpers (spans, diagnostics, names) and one ``_e_<rule>``
handler per expression rule; a rule without a handler is reported as ``unsupported: X`` at its
position.  Names are resolved to their scope here, and numeric constants are folded with the
shared op table.  ``shapedsl.frontend.lower.Lowerer`` adds modules, functions and statements.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

from lark import Token, Tree

from shapedsl.frontend import names as B
from shapedsl import ir
from shapedsl.diagnostics import Span, error, warning
from shapedsl.ir import Scope, T
from shapedsl.limits import DEFAULT_LIMITS
from shapedsl.ops import BINARY_SYMBOLS, COMPARE_SYMBOLS, Op, apply
from shapedsl.frontend.preamble import documented
from shapedsl.frontend.parse import check_tree_shape, normalize_name, parse_text
from shapedsl.frontend.strings import Field, LiteralError, decode_plain, split_fstring, split_prefix
from shapedsl.values import ATTRIBUTES

_UNSUPPORTED = {
    "lambdef": "lambda", "lambdef_nocond": "lambda", "walrus": "assignment expression (:=)",
    "yield_expr": "yield", "yield_from": "yield from", "yield_stmt": "yield", "await_op": "await",
    "star_expr": "starred expression", "set": "set literal", "setcomp": "set comprehension",
    "starargs": "*args in a call", "kwargs": "**kwargs in a call", "dict_unpack": "** in a dict",
    "try_stmt": "try statement", "with_stmt": "with statement", "async_stmt": "async",
    "global_stmt": "global statement", "nonlocal_stmt": "nonlocal statement",
    "del_stmt": "del statement", "decorated": "decorator", "classdef": "class definition",
    "expr": "bitwise operator '|'", "xor_expr": "bitwise operator '^'",
    "and_expr": "bitwise operator '&'", "shift_expr": "shift operator",
    "ellipsis": "'...' as a value",
}
PREAMBLE_NAMES = frozenset(documented())     # the default operations a copied preamble may define
VALUE_ATTRS = frozenset().union(*ATTRIBUTES.values())
_ANNOTATION_TYPES = {"float": T.FLOAT, "int": T.INT, "bool": T.BOOL, "str": T.STR,
                     "CoordFrame": T.FRAME, "Part": T.PART, "list": T.LIST, "List": T.LIST,
                     "tuple": T.TUPLE, "Tuple": T.TUPLE, "dict": T.DICT, "Dict": T.DICT}


class _Fatal(Exception):
    """Stops lowering of the current statement; its diagnostic is already recorded."""


@dataclass
class _Scope:
    names: set[str]
    is_function: bool
    defs: dict[str, str] = field(default_factory=dict)   # nested def name -> qualified name
    qualname: str = ""


def span_of(node, filename: str, offset: tuple[int, int] | None = None) -> Span:
    if isinstance(node, Token):
        line, col = node.line or 1, node.column or 1
        end_line, end_col = node.end_line or line, node.end_column or col + len(node)
    else:
        meta = node.meta
        if getattr(meta, "empty", True):
            return Span.unknown(filename)
        line, col, end_line, end_col = meta.line, meta.column, meta.end_line, meta.end_column
    if offset is not None:  # an f-string field, parsed on its own
        base_line, base_col = offset
        if line == 1:
            col, end_col = col + base_col - 1, (end_col + base_col - 1 if end_line == 1 else end_col)
        line, end_line = line + base_line - 1, end_line + base_line - 1
    return Span(filename, line, col, end_line, end_col)


class ExprLowerer:
    """Expression lowering and the helpers every part of the visitor uses."""

    undefined: set[str]          # names that are defined nowhere (they raise NameError when run)

    # ------------------------------------------------------------ helpers
    def span(self, node) -> Span:
        return span_of(node, self.filename, self.offset)

    def err(self, code: str, node, message: str, hint: str | None = None) -> _Fatal:
        self.diags.append(error(code, self.span(node) if not isinstance(node, Span) else node, message, hint))
        return _Fatal()

    def warn(self, code: str, node, message: str, hint: str | None = None) -> None:
        self.diags.append(warning(code, self.span(node) if not isinstance(node, Span) else node, message, hint))

    def unsupported(self, node, what: str | None = None, hint: str | None = None) -> _Fatal:
        what = what or _UNSUPPORTED.get(node.data if isinstance(node, Tree) else "", None) or \
            (node.data if isinstance(node, Tree) else str(node)).replace("_", " ")
        return self.err("SD200", node, f"unsupported: {what}", hint)

    def name_of(self, tok: Token) -> str:
        name = normalize_name(str(tok))
        if name.startswith("__") and name.endswith("__") or name.startswith("__"):
            raise self.err("SD202", tok, f"dunder name '{name}' is not allowed",
                           "names with two leading underscores reach interpreter internals")
        return name

    # ------------------------------------------------------------ expressions
    def testlist(self, node):
        if isinstance(node, Tree) and node.data in ("testlist", "testlist_star_expr", "exprlist"):
            items = _no_commas(node.children)
            if len(items) == 1 and len(items) == len(node.children):
                return self.expr(items[0])
            return ir.TupleExpr(tuple(self.expr(i) for i in items), self.span(node))
        return self.expr(node)

    def expr(self, node):
        if isinstance(node, Token):
            raise self.unsupported(node, f"token {node!s}")
        handler = getattr(self, f"_e_{node.data}", None)
        if handler is None:
            raise self.unsupported(node)
        return handler(node)

    def _e_var(self, node):
        tok = node.children[0]
        name = self.name_of(tok)
        sp = self.span(node)
        for depth, scope in enumerate(reversed(self.scopes)):
            if name in scope.names:
                if name in scope.defs and self.current_fn:
                    self.calls.setdefault(self.current_fn, set()).add((scope.defs[name], sp))
                return ir.Name(name, sp, Scope.LOCAL, depth)
        if name in self.globals:
            if name in self.facades and not self._attribute_base:
                raise self.unsupported(node, f"module '{self.facades[name]}' used as a value",
                                       f"use {self.facades[name]}.<name> directly")
            if name in self.signatures and self.current_fn:
                self.calls.setdefault(self.current_fn, set()).add((name, sp))
            return ir.Name(name, sp, Scope.GLOBAL)
        if name in ("make_part", "group_parts"):
            return ir.Name(name, sp, Scope.GLOBAL)
        if name in B.EXCEPTIONS:
            raise self.unsupported(node, f"exception class {name} used as a value",
                                   "exception classes appear only in `raise`")
        if name in B.FUNCTIONS:
            return ir.Name(name, sp, Scope.BUILTIN)
        if name in B.FORBIDDEN:
            raise self.err("SD203", node, f"'{name}' is not allowed ({B.FORBIDDEN[name]})")
        # CPython raises NameError only when the line runs: report it (a check error that does
        # not stop loading, see RUN_TIME_CODES) and lower it to a global lookup that raises it
        self.diags.append(error("SD301", sp, f"name '{name}' is not defined",
                                f"add 'import {name}' at the top of the file" if name in B.MODULE_MEMBERS else None))
        self.undefined.add(name)
        return ir.Name(name, sp, Scope.GLOBAL)

    def _e_const_none(self, node):
        return ir.Const(None, self.span(node))

    def _e_const_true(self, node):
        return ir.Const(True, self.span(node))

    def _e_const_false(self, node):
        return ir.Const(False, self.span(node))

    def _e_number(self, node):
        tok = node.children[0]
        text = str(tok).replace("_", "")
        if tok.type == "IMAG_NUMBER":
            raise self.unsupported(node, "complex number")
        try:
            value = float(text) if tok.type == "FLOAT_NUMBER" else int(text, 0)
        except ValueError:
            raise self.err("SD101", node, f"invalid number literal {str(tok)!r}")
        # 2**63 is allowed only as the operand of a unary minus (see _e_factor)
        if type(value) is int and not value <= (1 << 63) - (0 if self._negating else 1):
            raise self.err("SD209", node, "integer literal does not fit in 64 bits")
        return ir.Const(value, self.span(node))

    def _e_strings(self, node):
        parts: list = []
        for s in node.children:
            tok = s.children[0]
            prefix = split_prefix(str(tok))[0]
            if "b" in prefix:
                raise self.unsupported(s, "bytes literal")
            try:
                if "f" in prefix:
                    where = self.span(tok)      # absolute, also inside an f-string field
                    for item in split_fstring(str(tok), where.line, where.col):
                        parts.append(item if isinstance(item, str) else self._fstring_field(item))
                else:
                    parts.append(decode_plain(str(tok)))
            except LiteralError as exc:
                msg = str(exc)
                code = "SD200" if msg.startswith("unsupported") else "SD101"
                raise self.err(code, Span(self.filename, exc.line, exc.col, exc.line, exc.col + 1), msg)
            except (ValueError, SyntaxError) as exc:
                raise self.err("SD101", s, f"invalid string literal: {exc}")
        if sum(len(p) for p in parts if isinstance(p, str)) > self.limits.max_literal_chars:
            raise self.err("SD209", node, f"string literal longer than {self.limits.max_literal_chars} characters")
        if all(isinstance(p, str) for p in parts):
            return ir.Const("".join(parts), self.span(node))
        merged: list = []
        for p in parts:
            if isinstance(p, str) and merged and isinstance(merged[-1], str):
                merged[-1] += p
            elif p != "":
                merged.append(p)
        return ir.FString(tuple(merged), self.span(node))

    def _fstring_field(self, f: Field) -> ir.FormattedValue:
        sub = parse_text(f.text.strip() + "\n", self.filename, start="eval_input") if "\n" not in f.text else None
        if sub is not None:
            check_tree_shape(sub, self.filename, self.limits)
        if sub is None:
            raise self.err("SD200", Span(self.filename, f.line, f.col), "unsupported: multi-line f-string field")
        lead = len(f.text) - len(f.text.lstrip())
        saved, self.offset = self.offset, (f.line, f.col + lead)
        try:
            value = self.testlist(sub.children[0])
        finally:
            self.offset = saved
        return ir.FormattedValue(value, f.conversion, f.spec, Span(self.filename, f.line, f.col))

    def _e_tuple(self, node):
        return ir.TupleExpr(tuple(self.expr(c) for c in _no_commas(node.children)), self.span(node))

    def _e_list(self, node):
        return ir.ListExpr(tuple(self.expr(c) for c in node.children), self.span(node))

    def _e_dict(self, node):
        keys, values = [], []
        for kv in node.children:
            if kv.data != "key_value":
                raise self.unsupported(kv)
            keys.append(self.expr(kv.children[0]))
            values.append(self.expr(kv.children[1]))
        return ir.DictExpr(tuple(keys), tuple(values), self.span(node))

    def _e_listcomp(self, node):
        return self._comprehension(node.children[0], ir.CompKind.LIST, node)

    def _e_genexp(self, node):
        return self._comprehension(node.children[0], ir.CompKind.GEN, node)

    def _e_dictcomp(self, node):
        return self._comprehension(node.children[0], ir.CompKind.DICT, node)

    def _comprehension(self, comp: Tree, kind: ir.CompKind, node):
        result, *clauses = comp.children
        groups: list[tuple[Tree, list[Tree]]] = []
        for cl in clauses:
            if cl.data == "comp_for":
                groups.append((cl, []))
            else:
                groups[-1][1].append(cl)
        names: set[str] = set()
        for cl, _ in groups:
            names |= {normalize_name(str(t)) for t in _target_names(cl.children[0])}
        first_iter = self.testlist(groups[0][0].children[1])       # evaluated in the enclosing scope
        self.scopes.append(_Scope(names, False, qualname=self.scopes[-1].qualname if self.scopes else ""))
        try:
            gens = []
            for i, (cl, ifs) in enumerate(groups):
                it = first_iter if i == 0 else self.testlist(cl.children[1])
                gens.append(ir.CompFor(self.target(cl.children[0]), it,
                                       tuple(self.expr(f.children[0]) for f in ifs), self.span(cl)))
            if kind is ir.CompKind.DICT:
                elt, value = self.expr(result.children[0]), self.expr(result.children[1])
            else:
                elt, value = self.expr(result), None
        finally:
            self.scopes.pop()
        return ir.Comprehension(kind, elt, value, tuple(gens), self.span(node))

    def _e_funccall(self, node):
        func_node, arglist = node.children
        func = self.expr(func_node) if not (isinstance(func_node, Tree) and func_node.data == "getattr") \
            else self._attribute(func_node, as_call=True)
        args, keywords = [], []
        for a in (arglist.children if arglist is not None else []):
            if isinstance(a, Tree) and a.data == "kwarg":
                kname = self.name_of(a.children[0])
                if any(k.name == kname for k in keywords):
                    raise self.err("SD101", a, f"keyword argument repeated: {kname}")
                keywords.append(ir.Keyword(kname, self.expr(a.children[1]), self.span(a)))
            elif isinstance(a, Tree) and a.data == "bare_genexp":
                if len(arglist.children) != 1:
                    raise self.err("SD101", a, "generator expression must be parenthesized")
                args.append(self._comprehension(a.children[0], ir.CompKind.GEN, a))
            else:
                if keywords:
                    raise self.err("SD101", a, "positional argument follows keyword argument")
                args.append(self.expr(a))
        if isinstance(func, ir.Name) and func.id in B.EXCEPTIONS and func.scope is Scope.BUILTIN:
            raise self.unsupported(node, f"calling {func.id} outside 'raise'")
        if isinstance(func, ir.Name) and func.scope is Scope.GLOBAL and func.id in self.signatures:
            self._check_arity(func.id, len(args), keywords, node)
        return ir.Call(func, tuple(args), tuple(keywords), self.span(node))

    def _check_arity(self, name: str, n_pos: int, keywords, node) -> None:
        params, required = self.signatures[name]
        # CPython raises these TypeErrors when the call runs (the interpreter does the same):
        # check errors that do not stop loading (RUN_TIME_CODES)
        if n_pos > len(params):
            self.err("SD302", node, f"{name}() takes {len(params)} positional arguments but {n_pos} were given")
            return
        for k in keywords:
            if k.name not in params:
                self.err("SD303", k.span, f"{name}() got an unexpected keyword argument '{k.name}'",
                         f"its parameters are: {', '.join(params)}")
                return
        given = set(params[:n_pos]) | {k.name for k in keywords}
        missing = [p for p in params[:required] if p not in given]
        if missing:
            self.err("SD302", node, f"{name}() missing required argument{'s' if len(missing) > 1 else ''}: "
                     + ", ".join(f"'{m}'" for m in missing))

    def _e_getattr(self, node):
        return self._attribute(node, as_call=False)

    def _attribute(self, node, as_call: bool):
        value_node, attr_tok = node.children
        attr = normalize_name(str(attr_tok))
        if attr.startswith("__") or attr in ("gi_frame", "gi_code", "f_globals", "f_locals", "f_back", "tb_frame",
                                             "cr_frame", "ag_frame", "mro", "func_globals", "format", "format_map"):
            code = "SD202" if attr.startswith("__") else "SD204"
            raise self.err(code, attr_tok, f"attribute '{attr}' is not allowed")
        self._attribute_base = True
        try:
            value = self.expr(value_node) if isinstance(value_node, Tree) and value_node.data == "var" \
                else None
        finally:
            self._attribute_base = False
        if value is None:
            value = self.expr(value_node)
        if isinstance(value, ir.Name) and value.scope is Scope.GLOBAL and value.id in self.undefined:
            return ir.Attribute(value, attr, self.span(node))     # the NameError comes first
        if isinstance(value, ir.Name) and value.scope is Scope.GLOBAL and value.id in self.facades:
            module = self.facades[value.id]
            members = B.MODULE_MEMBERS[module]
            if module == "random" and attr in B.FORBIDDEN_RANDOM:
                raise self.err("SD203", attr_tok, f"'random.{attr}' is not allowed ({B.FORBIDDEN_RANDOM[attr]})")
            if attr not in members:
                raise self.err("SD204", attr_tok, f"'{module}.{attr}' is not available")
            return ir.Attribute(value, attr, self.span(node))
        if attr in VALUE_ATTRS or (as_call and attr in B.METHOD_NAMES):
            return ir.Attribute(value, attr, self.span(node))
        if attr in B.METHOD_NAMES:
            raise self.unsupported(node, f"method '{attr}' used as a value", f"call it: .{attr}(...)")
        raise self.err("SD204", attr_tok, f"attribute '{attr}' is not allowed",
                       "frames and parts have width, height, depth, x_pos, y_pos, z_pos, dimensions, position"
                       + (", name" if attr == "label" else ""))

    def _e_getitem(self, node):
        value_node, sub = node.children
        items = _no_commas(sub.children)
        if len(items) == 1 and len(items) == len(sub.children):
            index = self._subscript(items[0])
        else:
            index = ir.TupleExpr(tuple(self._subscript(i) for i in items), self.span(sub))
        return ir.Subscript(self.expr(value_node), index, self.span(node))

    def _subscript(self, node):
        if isinstance(node, Tree) and node.data == "slice":
            lower, upper, sliceop = node.children
            step = sliceop.children[0] if sliceop is not None else None
            return ir.Slice(*(self.expr(x) if x is not None else None for x in (lower, upper, step)), self.span(node))
        return self.expr(node)

    def _binop_chain(self, node):
        items = node.children
        left = self.expr(items[0])
        for i in range(1, len(items), 2):
            sym = str(items[i])
            if sym not in BINARY_SYMBOLS:
                raise self.unsupported(items[i], f"operator '{sym}'")
            right = self.expr(items[i + 1])
            if sym == "%" and isinstance(left, ir.Const) and isinstance(left.value, str) and \
                    re.search(r"%[-+ #0]*(\*|\d*\.\*)", left.value):
                raise self.unsupported(items[i], "computed width (*) in %-formatting", "use an f-string")
            sp = self.span(node)
            sp = Span(sp.file, sp.line, sp.col, right.span.end_line or sp.end_line, right.span.end_col or sp.end_col)
            left = _fold(ir.BinOp(BINARY_SYMBOLS[sym], left, right, sp))
        return left

    _e_arith_expr = _binop_chain
    _e_term = _binop_chain

    def _e_power(self, node):
        base, exp = node.children
        return _fold(ir.BinOp(Op.POW, self.expr(base), self.expr(exp), self.span(node)))

    def _e_factor(self, node):
        op_tok, operand = node.children
        sym = str(op_tok)
        if sym == "~":
            raise self.unsupported(op_tok, "bitwise operator '~'")
        self._negating = sym == "-" and isinstance(operand, Tree) and operand.data == "number"
        try:
            value = self.expr(operand)
        finally:
            self._negating = False
        self._attribute_base = False   # lowering the `m` of `m.attr` (a module may stand there)
        return _fold(ir.UnaryOp(Op.NEG if sym == "-" else Op.POS, value, self.span(node)))

    def _e_not_op(self, node):
        return ir.UnaryOp(Op.NOT, self.expr(node.children[0]), self.span(node))

    def _e_comparison(self, node):
        items = node.children
        left = self.expr(items[0])
        ops, comps = [], []
        for i in range(1, len(items), 2):
            sym = " ".join(str(t) for t in items[i].children)
            ops.append(COMPARE_SYMBOLS[sym])
            comps.append(self.expr(items[i + 1]))
            if sym in ("is", "is not") and not (_singleton(comps[-1]) or _singleton(comps[-2] if i > 1 else left)):
                # whether equal numbers or strings are one object is CPython's implementation detail
                raise self.unsupported(items[i], f"'{sym}' between values other than None, True or False",
                                       "compare values with == or !=")
        return ir.Compare(left, tuple(ops), tuple(comps), self.span(node))

    def _e_and_test(self, node):
        return ir.BoolOp(True, tuple(self.expr(c) for c in node.children), self.span(node))

    def _e_or_test(self, node):
        return ir.BoolOp(False, tuple(self.expr(c) for c in node.children), self.span(node))

    def _e_ternary(self, node):
        body, test, orelse = node.children
        return ir.IfExp(self.expr(test), self.expr(body), self.expr(orelse), self.span(node))


# ---------------------------------------------------------------- tree utilities
def _singleton(node) -> bool:
    return isinstance(node, ir.Const) and (node.value is None or type(node.value) is bool)


def _no_commas(children):
    return [c for c in children if not (isinstance(c, Token) and c.type == "COMMA")]


def _target_names(node) -> list[Token]:
    out = []
    stack = [node]
    while stack:
        n = stack.pop()
        if isinstance(n, Tree):
            if n.data == "var":
                out.append(n.children[0])
            elif n.data in ("testlist_star_expr", "exprlist", "testlist", "tuple", "list", "star_expr"):
                stack.extend(n.children)
    return out


_FOLDABLE = (int, float, bool)


def _fold(node):
    """Constant-fold numeric operators with the shared op table; leave anything that raises."""
    try:
        if isinstance(node, ir.BinOp) and isinstance(node.left, ir.Const) and isinstance(node.right, ir.Const):
            a, b = node.left.value, node.right.value
            if type(a) in _FOLDABLE and type(b) in _FOLDABLE:
                return ir.Const(apply(node.op, (a, b), DEFAULT_LIMITS), node.span)
        if isinstance(node, ir.UnaryOp) and isinstance(node.operand, ir.Const) and type(node.operand.value) in _FOLDABLE:
            return ir.Const(apply(node.op, (node.operand.value,), DEFAULT_LIMITS), node.span)
    except Exception:
        pass
    return node
