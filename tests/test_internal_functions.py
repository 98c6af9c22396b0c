"""functions.inc's internal functions give POV-Ray's values, and each is one definition.

POV-Ray ``#debug``s every internal function at a few points (on the y axis too,
where several move x off it) with parameters that take each branch of the
conditional ones; povc must print the same nine digits.  The stack machine's
program of each formula gives numpy's values from the same formula.
"""
import numpy as np
import pytest

from debug_output import povc_lines, povray_lines, write_scene
from oracles.internal_numpy import ORACLES
from sdl.functions import functions_inc_names
from tracer import compiled, noise
from tracer.functions import Call, Function, Num, Var
from tracer.functions import internal
from tracer.functions.program import program

PARAMS = [1.1, 0.7, 0.45, 1.3, 0.25, 2.0, 0.6, 1.7, 0.35, 0.9]
# parameter sets: counts, octaves and generators where the function has them; each branch of
# f_helix1/f_helix2/f_spiral's cross-section (1 circle, 0 square, else superellipse) and ROT2D on and off
SETS = {
    "f_polytubes": [[3, 0.6, 0.1, 0.05, 0.0, 0.01]],
    "f_ridge": [[2.0, 3.5, 0.5, 0.4, 0.6, 2], [2.0, 3, 0.5, 0.4, 0.3, 1]],
    "f_ridged_mf": [[0.5, 2.0, 4, 1.0, 2.0, 2]],
    "f_hetero_mf": [[0.5, 2.0, 3.5, 0.3, 1, 2]],
    "f_noise_generator": [[1]],
    "f_helix1": [[2, 3, 0.2, 0.8, 1.1, 0.5, 30], [2, 3, 0.2, 0.8, 1.1, 1, 0], [1, 2, 0.2, 0.8, 1.1, 0, 0]],
    "f_helix2": [[0, 2, 0.3, 0.5, 0, 1, 0], [0, 2, 0.3, 0.5, 0, 0.5, 0], [0, 2, 0.3, 0.5, 0, 0, 0]],
    "f_spiral": [[0.3, 0.1, 1.5, 0, 0, 0.6], [0.3, 0.1, 1.5, 0, 0, 1], [0.3, 0.1, 1.5, 0, 0, 0]],
    "f_helical_torus": [[1, 6, 0.3, 0.05, 0.1, 0.12, 0.9, 3, 1.2, 0.4]],
    "f_devils_curve_2d": [[1, 1.2, 0.8, 0, 0, 0], [1, 1.2, 0.8, 1, 0.5, 0], [1, 1.2, 0.8, 1, 0.5, 30]],
    "f_algbr_cyl1": [[1, 10, 0, 1, 0], [1, 10, 1, 0.3, 45]],
    "f_enneper": [[1]],
}
POINTS = [(0.3, 0.4, -0.5), (1.2, -0.7, 0.9), (0, 0.5, 0), (-0.8, 0.1, 0.05), (0.05, 0.1, 0.15),
          (0.5, -0.2, 0.1)]


def _parameter_sets(name, arity):
    return SETS.get(name, [PARAMS[:arity - 3]])


def _scene():
    lines = ['#include "functions.inc"']
    for number, name in sorted(functions_inc_names().items()):
        entry = internal.BY_NUMBER[number]
        for k, params in enumerate(_parameter_sets(name, entry.arity)):
            for i, point in enumerate(POINTS):
                args = ", ".join(str(v) for v in (*point, *params))
                # short labels: POV-Ray wraps long #debug lines
                lines.append(f'#debug concat("|{number}.{k}.{i} ", str({name}({args}), 0, 9), "\\n")')
    return "\n".join(lines)


def test_every_function_functions_inc_declares_is_there():
    declared = functions_inc_names()
    assert len(declared) == 78
    assert set(declared) <= set(internal.BY_NUMBER)
    for number, name in declared.items():
        assert internal.BY_NUMBER[number].name == name
    assert 77 not in declared                   # f_pattern: POV-Ray's own, functions.inc has none
    assert set(internal.BY_NUMBER) == set(range(79)) and internal.BY_NUMBER[77].name == "f_pattern"


def test_internal_functions_match_povray_line_by_line(povray, tmp_path):
    scene = write_scene(tmp_path, "internal.pov", _scene())
    extra = [f"+L{povray.include_dir}"] if povray.include_dir else []
    expected = povray_lines(povray, scene, *extra)
    assert len(expected) > 450
    assert povc_lines(scene) == expected


FORMULA_ONLY = sorted(name for name, e in internal.REGISTRY.items() if e.implementation is None)


def test_most_are_defined_by_their_formula_alone():
    assert len(FORMULA_ONLY) == 73
    numpy_only = sorted(n for n, e in internal.REGISTRY.items() if e.tree is None)
    assert "f_polytubes" in numpy_only and "f_ridge" in numpy_only


@pytest.mark.parametrize("name", FORMULA_ONLY)
def test_the_machine_computes_what_numpy_computes(name):
    entry = internal.REGISTRY[name]
    params = _parameter_sets(name, entry.arity)[-1]
    call = Call(name, (Var("x"), Var("y"), Var("z"), *(Num(float(v)) for v in params)))
    function = Function(("x", "y", "z"), call, name)
    prog = program(function)
    assert prog is not None, f"{name} should run on the stack machine"
    rng = np.random.default_rng(3)
    p = rng.uniform(-2, 2, (500, 3))
    p[:3] = [(0, 0.5, 0), (0, 0, 0), (1, 0, 0)]
    x, y, z = (np.ascontiguousarray(p[:, k]) for k in range(3))
    values, table = noise.tables()
    machine = np.empty(len(p))
    compiled.load().evaluate(prog.code, prog.constants, x, y, z, values, table, machine)
    expected = np.asarray(function(x, y, z), dtype=np.float64)
    assert np.allclose(machine, expected, rtol=1e-12, atol=1e-12, equal_nan=True)


@pytest.mark.parametrize("name", sorted(ORACLES))
def test_the_first_seventeen_s_formulas_give_their_old_numpy_values(name):
    entry = internal.REGISTRY[name]
    params = [float(v) for v in _parameter_sets(name, entry.arity)[-1]]
    if name == "f_superellipsoid":
        params = [0.5, 0.8]
    rng = np.random.default_rng(4)
    x, y, z = rng.uniform(-2, 2, (3, 500))
    function = Function(entry.tree[0], Call(name, tuple(Var(n) for n in entry.tree[0])), name)
    assert entry.implementation is None
    assert np.allclose(function(x, y, z, *params), ORACLES[name](x, y, z, *params), rtol=1e-12, atol=1e-12)
