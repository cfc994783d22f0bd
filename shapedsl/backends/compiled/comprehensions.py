"""Comprehensions in the compiled path: how :class:`shapedsl.backends.compiled.compiler.FunctionCompiler`
emits a list, dict or generator comprehension as a nested Python function (its own scope, as in
CPython and the interpreter), each item charged a loop turn; a generator expression a built-in
consumes whole at once can be collected eagerly with ``iterate``'s per-item charge.
"""
from __future__ import annotations

from shapedsl import ir
from shapedsl import steps as STEPS
from shapedsl.backends.compiled.specialise import ListOf, is_shape


class ComprehensionEmitter:
    """The comprehension-emitting part of :class:`shapedsl.backends.compiled.compiler.FunctionCompiler` (a mixin)."""

    def e_Comprehension(self, node, collect: bool = False):
        """A comprehension in a nested function (its own scope).  ``collect``: a generator
        expression that a built-in consumes whole at once (``iterate``'s ``_counted``), run
        eagerly into a list, each item charged as ``_counted`` charges it after it is made."""
        gens = node.generators
        first = self.ex(gens[0].iter)
        it = self.tmp()
        self.raising(f"{it} = _iter({first})", gens[0].span)
        fname = self.tmp()
        saved_bound, saved_loops = set(self.bound), self.loops
        self.loops = []
        self.outer.append(frozenset(saved_bound))    # the enclosing scope's names bound now
        self.emit(f"def {fname}({it}):")
        with self.block():
            out = None
            if node.kind is not ir.CompKind.GEN or collect:
                out = self.tmp()
                self.emit(f"{out} = {'{}' if node.kind is ir.CompKind.DICT else '[]'}")
            saved_assigned, saved_items = self.assigned, self.comp_items
            self.assigned, self.comp_items = set(), []
            for g in gens:
                for name in (n.id for n in ir.target_names(g.target)):
                    self.bound.discard(name)
                    self.emit(f"{self.local(name)} = _U")
            self.comp_level(node, 0, it, out, collect, self.item_kind(first))
            items = self.comp_items
            self.assigned, self.comp_items = saved_assigned, saved_items
            if out:
                self.emit(f"return {out}")
        self.outer.pop()
        self.bound, self.loops = saved_bound, saved_loops
        t = self.tmp()
        self.emit(f"{t} = {fname}({it})")
        if node.kind is not ir.CompKind.GEN:
            # rt.alloc(check_size(t)), inline: the length limit, then the cells of a list or dict
            self.emit(f"if _len({t}) > {self.limits.list_length}: _check_size({t}, _L)")
            self.cells(f"_len({t}) + 1")
        if (node.kind is ir.CompKind.LIST or collect) and len(items) == 1 and is_shape(items[0]):
            self.lists[t] = ListOf(items[0])       # every item it appends has this kind
        return t

    def item_kind(self, src: str):
        """The kind of every item of ``src`` (a range's, or a display's common one), or None."""
        if src in self.ranges:
            return "i"
        if src in self.iters:
            return self.iters[src]
        shape = self.kind(src)
        if type(shape) is ListOf:
            return shape.item
        if type(shape) is tuple and shape and shape.count(shape[0]) == len(shape):
            return shape[0]
        return None

    def comp_level(self, node, level: int, it: str, out, collect: bool = False, kind=None) -> None:
        gen = node.generators[level]
        if level > 0:
            src = self.ex(gen.iter)
            kind = self.item_kind(src)
            it = self.tmp()
            self.raising(f"{it} = _iter({src})", gen.span)
        item = self.tmp()
        self.mark(item, kind)
        self.emit("try:")
        with self.block():
            self.emit(f"for {item} in {it}:")
            with self.block():
                self.charge_step()
                self.assign(gen.target, item)
                for c in gen.ifs:
                    self.emit(f"if not {self.ex(c)}: continue")
                if level < len(node.generators) - 1:
                    self.comp_level(node, level + 1, None, out, collect)
                elif node.kind is ir.CompKind.DICT:
                    key = self.ex(node.elt)
                    value = self.ex(node.value)
                    self.emit(f"if _type({key}) in _CONT: rt.key_check({key})")
                    self.raising(f"{out}[{key}] = {value}", node.span)
                elif node.kind is ir.CompKind.LIST:
                    v = self.ex(node.elt)
                    self.comp_items.append(self.kind(v))
                    self.emit(f"{out}.append({v})")
                elif collect:
                    v = self.ex(node.elt)
                    self.comp_items.append(self.kind(v))
                    self.charge_step(STEPS.ITEM)
                    self.emit(f"{out}.append({v})")
                else:
                    self.emit(f"yield {self.ex(node.elt)}")
        self.emit("except _PYE as _e:")
        self.emit(f"    raise _pyerr(_e, {self.k(gen.span)}) from None")

