"""A function tree as a postfix program for the compiled kernels' stack machine.

numpy evaluates a function one operation at a time over a whole batch of
points; a root search needs it at one point after another, each depending
on the last.  For that the tree becomes a program, as POV-Ray's own
function VM runs it: a list of (opcode, argument) pairs evaluated with a
small stack, the point's coordinates in slots 0-2.  A call of a declared
function (or of an internal one that has a formula) evaluates its
arguments into fresh slots and runs the callee's body on them.

``program`` returns None for anything the machine lacks (an unknown
internal function, Perlin noise, noise parameters that vary, a pigment or
pattern function's call): those functions stay numpy's.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .compile import Function, fold
from .expr import Apply, Call, Num, Op, Var
from .pigment import PatternCall, PigmentCall
from . import internal
from ..compiled.layout import FUNCTION_OPCODES, MAX_SLOTS, MAX_STACK

# the machine's opcodes (declared with the kernels' data layout; kernels/function_vm.py runs them)
OP = {name: code for code, name in enumerate(FUNCTION_OPCODES)}

BINARY = {"+": "ADD", "-": "SUB", "*": "MUL", "/": "DIV", "^": "POW", "<": "LT", "<=": "LE", "==": "EQ",
          "!=": "NE", ">": "GT", ">=": "GE", "&": "AND", "|": "OR"}
UNARY = {"neg": "NEG", "not": "NOT"}
CALLS = {"abs": "ABS", "sqrt": "SQRT", "exp": "EXP", "log": "LOG10", "ln": "LN", "sin": "SIN", "cos": "COS",
         "tan": "TAN", "asin": "ASIN", "acos": "ACOS", "atan": "ATAN", "sinh": "SINH", "cosh": "COSH",
         "tanh": "TANH", "asinh": "ASINH", "acosh": "ACOSH", "atanh": "ATANH", "floor": "FLOOR",
         "ceil": "CEIL", "int": "TRUNC", "radians": "RADIANS", "degrees": "DEGREES", "sqr": "SQR",
         "pow": "POW", "atan2": "ATAN2", "mod": "FMOD"}
# internal functions the machine computes itself (noise), by their arguments after x, y, z
NOISE_FUNCTIONS = {"f_noise3d": ("NOISE", 0), "f_noise_generator": ("NOISE", 1),
                   "f_ridged_mf": ("RIDGED_MF", 6), "f_hetero_mf": ("HETERO_MF", 6)}


class Unsupported(Exception):
    """Something the stack machine does not compute."""


@dataclass
class Program:
    code: np.ndarray        # (n, 2) int64: opcode, argument
    constants: np.ndarray   # float64, CONST's argument indexes it
    slots: int
    depth: int              # the most stack entries it uses


class _Builder:
    def __init__(self, generator: int):
        self.code, self.constants, self.slots = [], [], 3
        self.depth = self.top = 0
        self.generator = generator

    def emit(self, name, arg=0, pops=0, pushes=1):
        self.code.append((OP[name], arg))
        self.top += pushes - pops
        self.depth = max(self.depth, self.top)

    def constant(self, value):
        self.constants.append(float(value))
        self.emit("CONST", len(self.constants) - 1)

    def body(self, node, env, stack):
        """Code for ``node``; ``env`` maps parameter names to slots (or to numbers)."""
        if isinstance(node, Num):
            return self.constant(node.value)
        if isinstance(node, Var):
            if node.name not in env:
                raise Unsupported(f"variable {node.name}")
            bound = env[node.name]
            if isinstance(bound, Num):
                return self.constant(bound.value)
            return self.emit("LOAD", bound)
        if isinstance(node, Op):
            for a in node.args:
                self.body(a, env, stack)
            if node.op == "?":
                return self.emit("WHERE", pops=3)
            table = UNARY if len(node.args) == 1 else BINARY
            if node.op not in table:
                raise Unsupported(f"operator {node.op}")
            return self.emit(table[node.op], pops=len(node.args))
        if isinstance(node, Call):
            return self.call(node, env, stack)
        if isinstance(node, (PigmentCall, PatternCall)):
            raise Unsupported("a pigment or pattern (only numpy evaluates them)")
        if isinstance(node, Apply):
            fn = node.function
            if fn in stack or len(node.args) != len(fn.params):
                raise Unsupported(f"function {fn.name}")
            return self.inline(fold(fn.body), fn.params, node.args, env, stack + (fn,))
        raise Unsupported(repr(node))

    def call(self, node, env, stack):
        name, args = node.name, node.args
        if name in ("min", "max"):
            self.body(args[0], env, stack)
            for a in args[1:]:
                self.body(a, env, stack)
                self.emit(name.upper(), pops=2)
            return None
        if name == "select":
            for a in args:
                self.body(a, env, stack)
            return self.emit(f"SELECT{len(args)}", pops=len(args))
        if name in CALLS:
            for a in args:
                self.body(a, env, stack)
            return self.emit(CALLS[name], pops=len(args))
        if name in NOISE_FUNCTIONS:
            op, extra = NOISE_FUNCTIONS[name]
            # numpy takes the parameters after x, y, z as single numbers: here they must be constants
            params = [self.resolve(fold(a), env) for a in args[3:]]
            if len(args) != 3 + extra or not all(isinstance(a, Num) for a in params):
                raise Unsupported(f"function {name} with varying parameters")
            generator = int(params[-1].value) & 3 if params else self.generator
            if generator == 3:
                raise Unsupported("Perlin noise")
            # NOISE takes x, y, z; the multifractals x, y, z and all six parameters
            given = args[:3] if op == "NOISE" else args
            for a in given:
                self.body(a, env, stack)
            return self.emit(op, generator, pops=len(given))
        entry = internal.lookup(name)
        if entry is None or entry.tree is None or len(args) != entry.arity:
            raise Unsupported(f"function {name}")
        params, tree = entry.tree
        return self.inline(fold(tree), params, args, env, stack)

    @staticmethod
    def resolve(node, env):
        """A parameter bound to a number stands for that number."""
        if isinstance(node, Var) and isinstance(env.get(node.name), Num):
            return env[node.name]
        return node

    def inline(self, body, params, args, env, stack):
        """Arguments into fresh slots (numbers are bound as they are), then the body with its
        parameters bound to them."""
        slots = {}
        for p, a in zip(params, args):
            a = self.resolve(fold(a), env)
            if isinstance(a, Num):
                slots[p] = a
                continue
            self.body(a, env, stack)
            slots[p] = self.slots
            self.emit("STORE", self.slots, pops=1, pushes=0)
            self.slots += 1
        self.body(body, slots, stack)


def program(function: Function, generator: int = 2):
    """The stack-machine program of a function of (x, y, z), or None if it needs numpy."""
    if not isinstance(function, Function) or len(function.params) != 3:
        return None
    builder = _Builder(int(generator) & 3)
    env = {p: k for k, p in enumerate(function.params)}
    try:
        builder.body(fold(function.body), env, (function,))
    except Unsupported:
        return None
    if builder.depth > MAX_STACK or builder.slots > MAX_SLOTS:
        return None
    return Program(np.array(builder.code, dtype=np.int64).reshape(-1, 2),
                   np.array(builder.constants + [0.0], dtype=np.float64), builder.slots, builder.depth)
