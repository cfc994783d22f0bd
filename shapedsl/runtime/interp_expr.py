"""Expressions of the reference interpreter: how each IR expression evaluates, with CPython's
operators and built-ins, under the run's step, size and integer limits.  A mixin of
:class:`shapedsl.runtime.interp.Interpreter`, which owns the statements and the run's state.
"""
from __future__ import annotations

from typing import Any

from shapedsl import ir
from shapedsl import steps as STEPS
from shapedsl.diagnostics import Span
from shapedsl.ir import Scope
from shapedsl.limits import Limits
from shapedsl.ops import LimitExceeded, Op, apply, check_size
from shapedsl.runtime import builtins as B
from shapedsl.runtime.objects import (_ALLOCATED, _CONTAINERS, _PY_ERRORS, Env, UserFunction, _pyerr, _Raised,
                                      unbound_error)
from shapedsl.values import ATTRIBUTES, CoordFrame, Part


class Expressions:
    """The ``e_*`` handlers and the value helpers they share (``eval``, ``truth``, ``subscript``,
    ``format_value``...); ``self`` is the running :class:`~shapedsl.runtime.interp.Interpreter`."""

    def eval(self, node):
        return _EVAL[type(node)](self, node)

    def truth(self, value, span: Span) -> bool:
        try:
            return bool(value)
        except _PY_ERRORS as exc:
            raise _pyerr(exc, span) from None

    def _str(self, value, span: Span) -> str:
        self.deep_check(value)
        try:
            return check_size(str(value), self.limits)
        except _PY_ERRORS as exc:
            raise _pyerr(exc, span) from None

    def e_Const(self, node):
        return node.value

    def e_Name(self, node: ir.Name):
        scope = node.scope
        if scope is Scope.LOCAL:
            env = self.env
            for _ in range(node.depth):
                env = env.parent
            try:
                return env.vars[node.id]
            except KeyError:
                raise unbound_error(node.id, node.depth, node.span) from None
        if scope is Scope.GLOBAL:
            try:
                return self.globals[node.id]
            except KeyError:
                raise _Raised("NameError", f"name '{node.id}' is not defined", node.span) from None
        return B.FUNCTIONS[node.id]

    def e_BinOp(self, node: ir.BinOp):
        # a + b + c + ... is a left-deep chain: walk its spine iteratively (same order as
        # CPython: the leftmost operand first, then each right operand), so long sums
        # never exhaust the Python stack
        spine = []
        while type(node) is ir.BinOp:
            spine.append(node)
            node = node.left
        acc = self.eval(node)
        for n in reversed(spine):
            b = self.eval(n.right)
            try:
                acc = apply(n.op, (acc, b), self.limits)
            except _PY_ERRORS as exc:
                raise _pyerr(exc, n.span) from None
            if type(acc) in _ALLOCATED:
                self.alloc(acc)
        return acc

    def deep_check(self, value) -> None:
        """Walk a value's nested containers (iteratively, charging a step per item) before
        CPython's C code walks them: aliased structures like [[[0]*1000]*1000]*1000 would
        otherwise make str(), == or hashing run for hours, and deep nesting crash the C stack."""
        if type(value) not in _CONTAINERS:
            return
        stack = [(value, 1)]
        while stack:
            v, depth = stack.pop()
            if depth > self.limits.value_depth:
                raise LimitExceeded("value_depth", f"values nested more than {self.limits.value_depth} deep")
            items = v.values() if type(v) is dict else v
            self.charge(STEPS.ITEM * (len(v) + (len(v) if type(v) is dict else 0)))
            for item in (list(v.keys()) + list(items)) if type(v) is dict else items:
                if type(item) in _CONTAINERS:
                    stack.append((item, depth + 1))

    def key_check(self, key) -> None:
        """A value CPython is about to hash and compare as a dict key (``d[k]``, ``d.get(k)``,
        a dict display or comprehension, ``dict(pairs)``): a tuple doubled 60 times hashes for
        ever in C, so its graph is charged first."""
        if type(key) in _CONTAINERS:
            self.deep_check(key)

    def e_UnaryOp(self, node: ir.UnaryOp):
        v = self.eval(node.operand)
        if node.op is Op.NOT:
            return not self.truth(v, node.span)
        try:
            return apply(node.op, (v,), self.limits)
        except _PY_ERRORS as exc:
            raise _pyerr(exc, node.span) from None

    def e_Compare(self, node: ir.Compare):
        left = self.eval(node.left)
        result = True
        for op, comp in zip(node.ops, node.comparators):
            right = self.eval(comp)
            if type(left) in _CONTAINERS or type(right) in _CONTAINERS:
                self.deep_check(left)
                self.deep_check(right)
            try:
                result = apply(op, (left, right), self.limits)
            except _PY_ERRORS as exc:
                raise _pyerr(exc, node.span) from None
            if not self.truth(result, node.span):
                return result
            left = right
        return result

    def e_BoolOp(self, node: ir.BoolOp):
        value = None
        for v in node.values:
            value = self.eval(v)
            truth = self.truth(value, node.span)
            if node.is_and and not truth or not node.is_and and truth:
                return value
        return value

    def e_IfExp(self, node: ir.IfExp):
        return self.eval(node.body if self.truth(self.eval(node.test), node.span) else node.orelse)

    def e_Call(self, node: ir.Call):
        f = node.func
        if type(f) is ir.Attribute:
            recv = self.eval(f.value)
            if isinstance(recv, B.Facade):
                fn = recv.attrs[f.attr]
            else:
                table = B.METHODS.get(type(recv))
                impl = table.get(f.attr) if table else None
                if impl is None:
                    fn = self._getattr(recv, f.attr, f.span)
                else:
                    args = [self.eval(a) for a in node.args]
                    kwargs = {k.name: self.eval(k.value) for k in node.keywords}
                    return self.call_method(impl, recv, f.attr, args, kwargs, node.span)
        else:
            fn = self.eval(f)
        args = [self.eval(a) for a in node.args]
        kwargs = {k.name: self.eval(k.value) for k in node.keywords}
        return self.call_value(fn, args, kwargs, node.span)

    def call_method(self, impl, recv, attr: str, args: list, kwargs: dict, span: Span):
        """A method of a built-in value (``impl`` from ``builtins.METHODS``), its growth charged."""
        try:
            result = impl(self, recv, args, kwargs)
            if result is None and type(recv) is list and attr in ("append", "insert"):
                self.cells += 1
            elif result is None and type(recv) is list and attr == "extend" and args \
                    and hasattr(args[0], "__len__"):
                self.cells += len(args[0])
            return self.alloc(result)
        except (_Raised, LimitExceeded):
            raise
        except _PY_ERRORS as exc:
            raise _pyerr(exc, span) from None

    def _getattr(self, recv, attr: str, span: Span):
        if isinstance(recv, B.Facade):
            return recv.attrs[attr]
        allowed = ATTRIBUTES.get(type(recv))
        if allowed is not None and attr in allowed:
            return getattr(recv, attr)
        raise _Raised("AttributeError", f"'{type(recv).__name__}' object has no attribute '{attr}'", span)

    def e_Attribute(self, node: ir.Attribute):
        return self._getattr(self.eval(node.value), node.attr, node.span)

    def e_Subscript(self, node: ir.Subscript):
        return self.subscript(self.eval(node.value), self.eval(node.index), node.span)

    def subscript(self, value, index, span: Span):
        try:
            if isinstance(value, (Part, CoordFrame, B.Builtin, B.Facade, UserFunction)):
                raise TypeError(f"'{type(value).__name__}' object is not subscriptable")
            if type(value) is dict:
                self.key_check(index)
            result = value[index]
        except _PY_ERRORS as exc:
            raise _pyerr(exc, span) from None
        if type(index) is slice and isinstance(result, (list, tuple, str)):
            self.charge(STEPS.ITEM * len(result))
            self.alloc(result)
        return result

    def e_Slice(self, node: ir.Slice):
        return slice(*(self.eval(x) if x is not None else None for x in (node.lower, node.upper, node.step)))

    def e_ListExpr(self, node: ir.ListExpr):
        return self.alloc([self.eval(e) for e in node.elts])

    def e_TupleExpr(self, node: ir.TupleExpr):
        return self.alloc(tuple(self.eval(e) for e in node.elts))

    def e_DictExpr(self, node: ir.DictExpr):
        out = {}
        for k, v in zip(node.keys, node.values):
            key = self.eval(k)
            value = self.eval(v)
            self.key_check(key)
            try:
                out[key] = value
            except _PY_ERRORS as exc:
                raise _pyerr(exc, k.span) from None
        return out

    def e_Comprehension(self, node: ir.Comprehension):
        gens = node.generators
        first = self.eval(gens[0].iter)          # evaluated in the enclosing scope, eagerly
        try:
            first_iter = iter(first)
        except _PY_ERRORS as exc:
            raise _pyerr(exc, gens[0].span) from None
        scope = Env({}, self.env)
        if node.kind is ir.CompKind.GEN:
            return self._generate(node, first_iter, scope)
        out: Any = {} if node.kind is ir.CompKind.DICT else []
        for item in self._produce(node, first_iter, scope):
            if node.kind is ir.CompKind.DICT:
                self.key_check(item[0])
                try:
                    out[item[0]] = item[1]
                except _PY_ERRORS as exc:
                    raise _pyerr(exc, node.span) from None
            else:
                out.append(item)
        return self.alloc(check_size(out, self.limits))

    def _generate(self, node, first_iter, scope):
        # A generator expression runs lazily, like CPython's, and restores the caller's scope
        # between items, since the consumer (sum, any, ...) runs in between.
        it = self._produce(node, first_iter, scope)
        while True:
            try:
                yield next(it)
            except StopIteration:
                return

    def _produce(self, node: ir.Comprehension, first_iter, scope: Env, level: int = 0):
        gen = node.generators[level]
        iterator = first_iter if level == 0 else None
        if iterator is None:
            saved = self.env
            self.env = scope
            try:
                iterable = self.eval(gen.iter)
            finally:
                self.env = saved
            try:
                iterator = iter(iterable)
            except _PY_ERRORS as exc:
                raise _pyerr(exc, gen.span) from None
        last = level == len(node.generators) - 1
        while True:
            try:
                item = next(iterator)
            except StopIteration:
                return
            except _PY_ERRORS as exc:
                raise _pyerr(exc, gen.span) from None
            self.charge(STEPS.LOOP_TURN)
            saved = self.env
            self.env = scope
            try:
                self.assign(gen.target, item)
                if not all(self.truth(self.eval(c), gen.span) for c in gen.ifs):
                    continue
                if not last:
                    produced = None
                else:
                    produced = ((self.eval(node.elt), self.eval(node.value))
                                if node.kind is ir.CompKind.DICT else self.eval(node.elt))
            finally:
                self.env = saved
            if last:
                yield produced
            else:
                yield from self._produce(node, None, scope, level + 1)

    def e_FString(self, node: ir.FString):
        out = []
        for part in node.parts:
            if type(part) is str:
                out.append(part)
                continue
            out.append(self.format_value(self.eval(part.value), part.conversion, part.spec, part.span))
        return self.alloc(check_size("".join(out), self.limits))

    def format_value(self, value, conversion: str, spec: str, span: Span) -> str:
        """One ``{value!conversion:spec}`` of an f-string."""
        value = B.plain(value)
        self.deep_check(value)
        try:
            if conversion == "r":
                value = repr(value)
            elif conversion == "s":
                value = str(value)
            elif conversion == "a":
                value = ascii(value)
            _check_spec(spec, self.limits)
            return format(value, spec)
        except LimitExceeded:
            raise
        except _PY_ERRORS as exc:
            raise _pyerr(exc, span) from None


def _check_spec(spec: str, limits: Limits) -> None:
    digits = "".join(c if c.isdigit() else " " for c in spec).split()
    if any(len(d) > 6 or int(d) > limits.string_length for d in digits):
        raise LimitExceeded("string_length", f"format spec {spec!r} asks for too wide a field")


_EVAL = {cls: getattr(Expressions, f"e_{cls.__name__}") for cls in (
    ir.Const, ir.Name, ir.BinOp, ir.UnaryOp, ir.Compare, ir.BoolOp, ir.IfExp, ir.Call, ir.Attribute,
    ir.Subscript, ir.Slice, ir.ListExpr, ir.TupleExpr, ir.DictExpr, ir.Comprehension, ir.FString)}
