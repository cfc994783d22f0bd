"""What a for loop, a comprehension or a generator expression of the numba code generator
iterates over, and what each of its turns charges.  Mixed into ``expr.ExprGen``.

``range`` (its arguments checked as CPython checks them), ``enumerate``, ``zip``, ``reversed``,
literal lists and tuples (iterated as tuples: nothing can alias them), constant tables (a dict
display bound once and otherwise only iterated: each loop reads the display's entries, see
:func:`constant_tables`) and any list value.  Every turn charges ``steps.LOOP_TURN`` and checks
the step limit, as the interpreter does.
"""
from __future__ import annotations

from shapedsl import ir, steps
from shapedsl.analysis.typeinfer import element
from shapedsl.ir import Scope
from shapedsl.backends.numba.types import Unsupported, conv, elem_of, from_infer

_NOT_CONST = object()


def const_value(node):
    """The value of a constant IR expression (a constant, or a tuple of them), else _NOT_CONST."""
    if isinstance(node, ir.Const) and type(node.value) in (int, float, str, bool):
        return node.value
    if isinstance(node, ir.TupleExpr):
        items = tuple(const_value(e) for e in node.elts)
        return _NOT_CONST if any(i is _NOT_CONST for i in items) else items
    return _NOT_CONST


def constant_tables(defn: ir.FunctionDef, unsafe) -> dict:
    """Locals bound once, to a dict display of constants (tuples of constants as keys), and
    otherwise only iterated (``for k, v in T.items()``, ``.keys()``, ``.values()``, ``T``):
    {name: the display}.  Nothing can change or observe such a dict but those loops, so each
    reads the display's entries (names read anywhere else keep their dict and decline)."""
    found: dict = {}
    for st in ir.walk(defn.body):
        if isinstance(st, ir.Assign) and len(st.targets) == 1 and isinstance(st.targets[0], ir.Name) \
                and isinstance(st.value, ir.DictExpr) and st.value.keys \
                and all(const_value(n) is not _NOT_CONST for n in (*st.value.keys, *st.value.values)):
            name = st.targets[0].id
            found[name] = None if name in found else st.value
    tables = {}
    for name, d in found.items():
        if d is None or name in unsafe:
            continue
        names = sum(isinstance(n, ir.Name) and n.id == name for n in ir.walk(defn.body))
        iterated = sum(_iterates(n, name) for n in ir.walk(defn.body))
        if names == 1 + iterated:                # the binding, and the loops
            tables[name] = d
    return tables


def walked_items(values) -> int:
    """How many items the interpreter's ``deep_check`` walks in these constant values (as
    :func:`const_value` gives them) and charges a step each: every item of every tuple, nested
    ones included.  A dict display's keys are walked so before they are hashed (``key_check``)."""
    return sum(len(v) + walked_items(v) for v in values if type(v) is tuple)


def _iterates(node, name: str) -> bool:
    """Whether ``node`` is a for loop or comprehension clause iterating over a view of ``name``."""
    it = node.iter if isinstance(node, (ir.For, ir.CompFor)) else None
    if isinstance(it, ir.Call) and isinstance(it.func, ir.Attribute) and it.func.attr in ("items", "keys", "values") \
            and not it.args and not it.keywords:
        it = it.func.value
    return isinstance(it, ir.Name) and it.id == name and it.depth == 0


class IterGen:
    """Iteration emission; needs what ``ExprGen`` needs (``expr``, ``unify``, ``emit``, ``ft``,
    ``tables``)."""

    def charge(self, cost: int) -> None:
        """The generated code charges ``cost`` steps (a cost of :mod:`shapedsl.steps`)."""
        self.emit(f"st[0] += {cost}")

    def loop_turn(self) -> None:
        """What each turn of a loop charges, with the step limit checked after it."""
        self.charge(steps.LOOP_TURN)
        self.emit("check_steps(st)")

    def clause_loop(self, clause: ir.CompFor, code: str, et) -> None:
        """The head of one ``for`` clause of a comprehension or generator expression over
        ``code``: each turn charged, the target bound and the clause's conditions tested; what
        follows is the loop's body, one level in."""
        item = self.fresh("it")
        self.emit(f"for {item} in {code}:")
        self.indent += 1
        self.loop_turn()
        self.store(clause.target, item, et)
        for cond in clause.ifs:
            self.emit(f"if not {self.test(cond)}:")
            self.emit("    continue")

    def iteration(self, it, span):
        """(code, item type) for what a for loop or comprehension iterates over."""
        if isinstance(it, ir.Call) and isinstance(it.func, ir.Name) and it.func.scope is Scope.BUILTIN \
                and not it.keywords:
            found = self._builtin_iteration(it, span)
            if found is not None:
                return found
        table = self._table_view(it)
        if table is not None:
            codes = [self.expr(e) for e in table]
            if len({t for _, t in codes}) != 1:
                raise Unsupported("iteration over a table whose entries differ in type", span)
            return "(" + "".join(c + ", " for c, _ in codes) + ")", codes[0][1]
        if isinstance(it, (ir.ListExpr, ir.TupleExpr)) and it.elts:
            # a literal iterated at once cannot be aliased: a tuple, not a typed list (faster)
            codes = [self.expr(e) for e in it.elts]
            et = from_infer(element(self.ft.of(it)), "an item of a literal")
            if et in ("P", "S", "E", "FS") or et in ("i", "f", "n", "b") or isinstance(et, tuple) and et[0] == "T":
                et, items = self.unify(et, codes)
                return "(" + "".join(c + ", " for c in items) + ")", et
        code, t = self.expr(it)
        et = elem_of(t)
        if et is None:
            raise Unsupported(f"iteration over {t}", span)
        return code, et

    def _builtin_iteration(self, it: ir.Call, span):
        """``range``, ``enumerate``, ``zip`` and ``reversed``: (code, item type), else None."""
        if it.func.id == "range":
            args = self._range_args(it, span)
            if len(args) == 3:
                args[2] = f"check_range_step({args[2]})"    # evaluated once, checked after
            return f"range({', '.join(args)})", "i"
        if it.func.id == "enumerate" and len(it.args) == 1:
            code, et = self.iteration(it.args[0], span)
            return f"enumerate({code})", ("T", ("i", et))
        if it.func.id == "zip" and len(it.args) >= 2:
            parts = [self.iteration(a, span) for a in it.args]
            return f"zip({', '.join(c for c, _ in parts)})", ("T", tuple(t for _, t in parts))
        if it.func.id == "reversed" and len(it.args) == 1:
            code, t = self.expr(it.args[0])
            if elem_of(t) is None:
                raise Unsupported(f"reversed() of {t}", span)
            return f"seq_reversed({code})", elem_of(t)
        return None

    def _range_args(self, it, span) -> list[str]:
        if not (isinstance(it, ir.Call) and isinstance(it.func, ir.Name) and it.func.id == "range"
                and it.func.scope is Scope.BUILTIN and 1 <= len(it.args) <= 3 and not it.keywords):
            raise Unsupported("iteration over something other than range()", span)
        args = []
        for a in it.args:
            code, t = self.expr(a)
            if t == "f":
                self.emit("raise TypeError()")   # range() of a float: CPython's TypeError
                return ["0"] * len(it.args)
            if t not in ("i", "b"):
                raise Unsupported("range() of a value that may be a float", a.span)
            args.append(conv(code, t, "i"))
        return args

    def _table_view(self, it):
        """The entries ``for ... in T.items()`` (``.keys()``, ``.values()``, ``T``) iterates over,
        as constant IR nodes, for a constant table ``T`` (``constant_tables``); else None.
        A repeated key keeps its first place and its last value, as a dict does."""
        view = "keys"
        if isinstance(it, ir.Call) and isinstance(it.func, ir.Attribute) and not it.args and not it.keywords:
            view, it = it.func.attr, it.func.value
        if not (isinstance(it, ir.Name) and it.scope is Scope.LOCAL and it.depth == 0 and it.id in self.tables
                and view in ("items", "keys", "values")):
            return None
        d = self.tables[it.id]
        entries: dict = {}
        for k, v in zip(d.keys, d.values):
            kv = const_value(k)
            entries[kv] = (entries[kv][0] if kv in entries else k, v)
        if view == "items":
            return [ir.TupleExpr((k, v), k.span) for k, v in entries.values()]
        return [kv[0] if view == "keys" else kv[1] for kv in entries.values()]
