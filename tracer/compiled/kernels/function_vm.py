"""The stack machine that runs function programs (``tracer/functions/program.py``), as POV-Ray runs its functions."""

import math

import numpy as np

from ..jit import kernel, variant
from ..layout import (ABS, ACOS, ACOSH, ADD, AND, ASIN, ASINH, ATAN, ATAN2, ATANH, CEIL, CONST, COS, COSH, DEGREES,
                      DIV, EQ, EXP, FLOOR, FMOD, GE, GT, HETERO_MF, LE, LN, LOAD, LOG10, LT, MAX, MAX_STACK, MIN, MUL,
                      NE, NEG, NOISE, NOT, OR, POW, RADIANS, RIDGED_MF, SCRATCH, SELECT3, SELECT4, SIN, SINH, SQR,
                      SQRT, STORE, SUB, TAN, TANH, TRUNC, WHERE)
from .noise import hetero_mf, noise, ridged_mf


@kernel(inline=True)
def _nan_min(a, b):
    """numpy's minimum: nan when either is."""
    if a != a or b != b:
        return math.nan
    return a if a < b else b


@kernel(inline=True)
def _nan_max(a, b):
    if a != a or b != b:
        return math.nan
    return a if a > b else b


@kernel
def run_program(code, constants, first, count, x, y, z, scratch, values, table):
    """Run ``count`` instructions of ``code`` from ``first`` at the point (x, y, z)."""
    s = 0
    scratch[MAX_STACK], scratch[MAX_STACK + 1], scratch[MAX_STACK + 2] = x, y, z
    for pc in range(first, first + count):
        op, arg = code[pc, 0], code[pc, 1]
        if op == LOAD:
            scratch[s] = scratch[MAX_STACK + arg]
            s += 1
            continue
        if op == CONST:
            scratch[s] = constants[arg]
            s += 1
            continue
        if op == STORE:
            s -= 1
            scratch[MAX_STACK + arg] = scratch[s]
            continue
        if op <= MAX:                       # two operands
            s -= 1
            a, b = scratch[s - 1], scratch[s]
            if op == ADD:
                v = a + b
            elif op == SUB:
                v = a - b
            elif op == MUL:
                v = a * b
            elif op == DIV:
                v = a / b
            elif op == POW:
                v = a ** b
            elif op == LT:
                v = 1.0 if a < b else 0.0
            elif op == LE:
                v = 1.0 if a <= b else 0.0
            elif op == EQ:
                v = 1.0 if a == b else 0.0
            elif op == NE:
                v = 1.0 if a != b else 0.0
            elif op == GT:
                v = 1.0 if a > b else 0.0
            elif op == GE:
                v = 1.0 if a >= b else 0.0
            elif op == AND:
                v = 1.0 if (a != 0 and b != 0) else 0.0
            elif op == OR:
                v = 1.0 if (a != 0 or b != 0) else 0.0
            elif op == ATAN2:
                v = math.atan2(a, b)
            elif op == FMOD:
                v = np.fmod(a, b)
            elif op == MIN:
                v = _nan_min(a, b)
            else:
                v = _nan_max(a, b)
            scratch[s - 1] = v
            continue
        if op <= SQR:                       # one operand
            a = scratch[s - 1]
            if op == NEG:
                v = -a
            elif op == NOT:
                v = 1.0 if a == 0 else 0.0
            elif op == ABS:
                v = abs(a)
            elif op == SQRT:
                v = math.sqrt(a) if a >= 0 else math.nan
            elif op == EXP:
                v = math.exp(a)
            elif op == LOG10:
                v = math.log10(a) if a > 0 else (-math.inf if a == 0 else math.nan)
            elif op == LN:
                v = math.log(a) if a > 0 else (-math.inf if a == 0 else math.nan)
            elif op == SIN:
                v = math.sin(a)
            elif op == COS:
                v = math.cos(a)
            elif op == TAN:
                v = math.tan(a)
            elif op == ASIN:
                v = math.asin(a) if abs(a) <= 1 else math.nan
            elif op == ACOS:
                v = math.acos(a) if abs(a) <= 1 else math.nan
            elif op == ATAN:
                v = math.atan(a)
            elif op == SINH:
                v = math.sinh(a)
            elif op == COSH:
                v = math.cosh(a)
            elif op == TANH:
                v = math.tanh(a)
            elif op == ASINH:
                v = math.asinh(a)
            elif op == ACOSH:
                v = math.acosh(a) if a >= 1 else math.nan
            elif op == ATANH:
                v = math.atanh(a) if abs(a) < 1 else (math.copysign(math.inf, a) if abs(a) == 1 else math.nan)
            elif op == FLOOR:
                v = np.floor(a)
            elif op == CEIL:
                v = np.ceil(a)
            elif op == TRUNC:
                v = np.trunc(a)
            elif op == RADIANS:
                v = a * (math.pi / 180.0)
            elif op == DEGREES:
                v = a * (180.0 / math.pi)
            else:
                v = a * a
            scratch[s - 1] = v
            continue
        if op == WHERE:
            s -= 2
            scratch[s - 1] = scratch[s] if scratch[s - 1] != 0 else scratch[s + 1]
        elif op == SELECT3:
            s -= 2
            scratch[s - 1] = scratch[s] if scratch[s - 1] < 0 else scratch[s + 1]
        elif op == SELECT4:
            s -= 3
            a = scratch[s - 1]
            scratch[s - 1] = scratch[s] if a < 0 else (scratch[s + 1] if a == 0 else scratch[s + 2])
        elif op == NOISE:                   # x, y, z (the generator is the argument)
            s -= 2
            scratch[s - 1] = noise(scratch[s - 1], scratch[s], scratch[s + 1], arg, values, table)
        else:                               # the multifractals: x, y, z and six parameters
            s -= 8
            b = s - 1
            if op == RIDGED_MF:
                scratch[b] = ridged_mf(scratch[b], scratch[b + 1], scratch[b + 2], scratch[b + 3], scratch[b + 4],
                                        scratch[b + 5], scratch[b + 6], scratch[b + 7], arg, values, table)
            else:
                scratch[b] = hetero_mf(scratch[b], scratch[b + 1], scratch[b + 2], scratch[b + 3], scratch[b + 4],
                                        scratch[b + 5], scratch[b + 6], scratch[b + 7], arg, values, table)
    return scratch[0]


# the machine as a function of its own, and inlined into the search's innermost step
# the machine inlined into the isosurface search's innermost step, too
run_program_inlined = variant(run_program, inline=True)


def evaluate(code, constants, x, y, z, values, table, out):
    """A program's value at points (x, y, z) into ``out`` (for tests and benchmarks)."""
    scratch = np.empty(SCRATCH)
    for i in range(x.shape[0]):
        out[i] = run_program(code, constants, 0, code.shape[0], x[i], y[i], z[i], scratch, values, table)
