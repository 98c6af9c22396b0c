"""The kernels' data layout is declared once (tracer/compiled/layout.py), and everyone agrees.

Each test here fails when two places that must agree part: the registry's kinds and the
generated dispatch, the opcodes of the function compiler and of the machine, the
declared argument types of the exported kernels and their parameters, the geometry the
flat table hands over and the parameters of the kernels that take it, the tables' fields
and the rows built from them.
"""
import inspect
import re

import numpy as np
import pytest

from tracer import shapes
from tracer.compiled import build, kernels, layout
from tracer.compiled.kernels import primitives
from tracer.flat import FlatPrimitives, split_flat
from tracer.functions import program
from tracer.shapes import Box, Sphere, Torus, base
from tracer import compiled


def _top_level_split(signature: str) -> list[str]:
    """Split a numba signature at its top-level commas (types like f8[:,::1] hold commas)."""
    parts, depth, word = [], 0, ""
    for ch in signature:
        depth += ch == "["
        depth -= ch == "]"
        if ch == "," and depth == 0:
            parts.append(word.strip())
            word = ""
        else:
            word += ch
    return parts + [word.strip()]


def test_kinds_come_from_the_registry_and_do_not_collide():
    kinds = [cls.row_kind for cls in shapes.PRIMITIVES]
    assert kinds == list(range(len(shapes.PRIMITIVES)))
    assert [layout.CSG, layout.ROUND_SPHERE, layout.INSTANCE, layout.ISOSURFACE, layout.HEIGHT_FIELD] == \
        list(range(len(kinds), len(kinds) + 5))
    # the closest-hit loop sends kinds from ISOSURFACE on to their searches: an INSTANCE row is walked
    assert layout.INSTANCE < layout.ISOSURFACE < layout.HEIGHT_FIELD
    # a bottom table's row's class sits above the visibility bits of ``casts``
    assert (layout.CASTS_SHADOW | layout.NO_IMAGE | layout.NO_REFLECTION) < 1 << layout.SHADE_SHIFT
    # a subclass without kernels of its own shares its parent's kind (a cylinder is a cone)
    assert shapes.Cylinder.row_kind == shapes.Cone.row_kind and shapes.Cylinder.kernels is shapes.Cone.kernels


def test_the_dispatch_has_one_branch_per_primitive():
    source = primitives.dispatch_source()
    for cls in shapes.PRIMITIVES:
        name = cls.kernels.__name__.rsplit(".", 1)[1]
        for fn in ("first", "crossings", "normal"):
            assert f"if kd == {cls.row_kind}:        # {cls.keyword}\n        return {name}.{fn}(" in source
    # four dispatch functions (local_crossings, local_normal, first_crossing, all_crossings)
    assert len(re.findall(r"if kd == \d+:", source)) == 4 * len(shapes.PRIMITIVES)


def test_the_function_compiler_and_the_machine_share_their_opcodes():
    assert program.OP == {name: code for code, name in enumerate(layout.FUNCTION_OPCODES)}
    assert program.OP["HETERO_MF"] == layout.HETERO_MF and program.OP["LOAD"] == layout.LOAD


@pytest.mark.parametrize("name", sorted(build.EXPORTS))
def test_each_exported_kernel_takes_what_the_build_declares(name):
    parameters = inspect.signature(kernels.EXPORTS[name]).parameters
    assert len(_top_level_split(build.EXPORTS[name])) == len(parameters), name


@pytest.mark.parametrize("name, before", [("closest", ["o", "d", "tmin", "tmax", "mode"]), ("trace_paths", ["o", "d"])])
def test_the_geometry_is_what_the_kernels_take(name, before):
    parameters = list(inspect.signature(kernels.EXPORTS[name]).parameters)
    geometry = list(layout.GEOMETRY)
    assert parameters[:len(before)] == before
    assert parameters[len(before):len(before) + len(geometry)] == geometry
    signature = _top_level_split(build.EXPORTS[name])
    assert signature[len(before):len(before) + len(geometry)] == list(layout.GEOMETRY.values())


def test_the_flat_table_hands_over_every_geometry_field_with_its_declared_type():
    rows, _ = split_flat([Sphere((0, 0, 0), 1), Box((1, 1, 1), (2, 2, 2)), Torus(1, 0.2)])
    geometry = FlatPrimitives(rows, compiled.load()).geometry
    for name, declared in layout.GEOMETRY.items():
        value = getattr(geometry, name)
        kind = {"f8": np.float64, "i8": np.int64}[declared[:2]]
        assert value.dtype == kind and value.ndim == declared.count(",") + 1, name
        assert value.flags.c_contiguous, name


def test_table_rows_are_filled_by_name_and_checked():
    row = layout.table_row(layout.FOG, DISTANCE=2, COLOR=[1, 2, 3, 4, 5], TYPE=1, OFFSET=0, ALT=0, UP=[0, 1, 0],
                           TURBULENT=0, TURBULENCE=[0, 0, 0], TURB_DEPTH=0.5, OCTAVES=6, OMEGA=0.5, LAMBDA=2)
    assert len(row) == layout.FOG_FIELDS == 20
    assert row[layout.FOG.COLOR + 4] == 5 and row[layout.FOG.UP + 1] == 1 and row[layout.FOG.LAMBDA] == 2
    with pytest.raises(ValueError, match="DISTANCE"):
        layout.table_row(layout.FOG, COLOR=[0] * 5)
    # every table's fields tile its row exactly
    for fields in (layout.ISO, layout.HF, layout.LIGHT, layout.FOG):
        assert list(fields[:-1]) == sorted(fields[:-1]) and fields[0] == 0 and fields.WIDTH > fields[-2]


def test_no_kind_or_opcode_is_numbered_by_hand_outside_the_layout():
    """Kinds, CSG opcodes and table widths are named in layout.py alone (the numbers of a
    primitive's row, PARAMETERS and MAX_CROSSINGS, in tracer/shapes/base.py, which the
    primitives import and layout.py takes them from)."""
    from pathlib import Path
    assert layout.MAX_CROSSINGS is base.MAX_CROSSINGS and layout.PARAMETERS is base.PARAMETERS
    root = Path(layout.__file__).resolve().parents[1]
    pattern = re.compile(r"^\s*\(?((SPHERE|BOX|CSG|LEAF|UNION|SOLID|POINT_LIGHT|BUMPS|LOAD)\s*,[^=\n]*=|"
                         r"(ISO_FIELDS|HF_FIELDS|FOG_FIELDS|LIGHT_FIELDS|MAX_CROSSINGS|MAX_DEPTH|MAX_STACK)\b[^=\n]*=\s*\d)",
                         re.M)
    offenders = [str(p.relative_to(root)) for p in root.rglob("*.py")
                 if p.name != "layout.py" and pattern.search(p.read_text())]
    assert offenders == ["shapes/base.py"]
    assert re.findall(r"^(\w+) = \d+", (root / "shapes" / "base.py").read_text(), re.M) == \
        ["PARAMETERS", "MAX_CROSSINGS"]


def test_trace_paths_takes_the_declared_tables_and_outputs_in_order():
    parameters = list(inspect.signature(kernels.EXPORTS["trace_paths"]).parameters)
    declared = ["o", "d", *layout.GEOMETRY, *layout.SCENE_TABLES, *layout.PATH_OUTPUTS]
    assert parameters == declared


def test_a_prepared_scene_hands_every_declared_table_with_its_type():
    from tracer import Camera, PointLight, Scene
    from tracer.prepared_scene import PreparedScene
    scene = Scene(camera=Camera.look_at(location=(0, 1, -4), look_at=(0, 0, 0), angle=45))
    scene.add(Sphere((0, 0, 0), 1))
    scene.lights.append(PointLight((3, 4, -5), (1, 1, 1)))
    ps = PreparedScene(scene)
    assert ps.path_tables is not None
    tables = ps.path_tables.scene_tables(np.zeros(4, np.int64))
    for name, declared in layout.SCENE_TABLES.items():
        value = getattr(tables, name)
        kind = {"f8": np.float64, "i8": np.int64}[declared[:2]]
        assert value.dtype == kind and value.ndim == declared.count(",") + 1, name
