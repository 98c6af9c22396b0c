"""Light types are one module each (tracer/lights), and everything else follows from the registry.

Each test fails when a place that must follow the registry parts from it: the kind codes, the
kernels' dispatch on kind, the light table's blocks, the scene model's kinds and defaults, the
SDL keywords; and the dispatch compiled must give, bit for bit, what its plain Python gives.
"""
import re
import types

import numpy as np
import pytest

from sdl import parse_text
from sdl.compiler.lights import LightRules
from tracer import AreaLight, PointLight, compiled, lights
from tracer import lighting as L
from tracer.compiled import layout
from tracer.compiled.kernels import lights as light_dispatch
from tracer.lights import base
from tracer.scene import LIGHT_DEFAULTS


def test_kinds_come_from_the_registry_in_module_order():
    """Every LightType with kernels of its own is registered, its kind its place in the list."""
    assert [cls.kind for cls in lights.LIGHT_TYPES] == list(range(len(lights.LIGHT_TYPES)))
    modules = [cls.kernels.__name__.rsplit(".", 1)[1] for cls in lights.LIGHT_TYPES]
    assert modules == sorted(modules) == ["cylinder", "point", "spotlight"]
    assert {cls.name for cls in lights.LIGHT_TYPES} == {"point", "spot", "cylinder"}
    assert layout.LIGHT is base.LIGHT and layout.LIGHT_TYPES is lights.LIGHT_TYPES
    assert lights.DEFAULT.name == "point" and lights.DEFAULT.keyword is None
    assert {m.__name__.rsplit(".", 1)[1] for m in lights.MODIFIERS} == {"area", "fading", "parallel"}


def test_the_dispatch_has_one_branch_per_type_for_each_step():
    source = light_dispatch.dispatch_source()
    for cls in lights.LIGHT_TYPES:
        name = cls.kernels.__name__.rsplit(".", 1)[1]
        assert re.search(rf"if kind == {cls.kind}:        # {cls.name}\n        lx, ly, lz, depth = {name}.toward\(",
                         source)
        assert re.search(rf"if kind == {cls.kind}:        # {cls.name}\n        att = {name}.attenuation\(", source)
    assert len(re.findall(r"if kind == \d+:", source)) == 2 * len(lights.LIGHT_TYPES)


def test_a_new_type_is_a_new_branch(monkeypatch):
    """The dispatch is written from the registry alone: one more type, one more branch each."""
    beam = types.ModuleType("tracer.lights.beam")
    fake = type("BeamType", (base.LightType,), {"name": "beam", "kernels": beam, "kind": len(lights.LIGHT_TYPES)})
    monkeypatch.setattr(lights, "LIGHT_TYPES", (*lights.LIGHT_TYPES, fake))
    source = light_dispatch.dispatch_source()
    assert "from tracer.lights import beam" in source
    assert f"elif kind == {fake.kind}:        # beam\n        att = beam.attenuation(" in source


def test_each_types_own_fields_fit_its_block_of_the_row():
    for cls in lights.LIGHT_TYPES:
        own = cls.own(PointLight((0, 1, 0), kind=cls.name, point_at=(0, 0, 0)))
        for column, value in own.items():
            assert base.LIGHT.OWN <= column and column + np.size(value) <= base.LIGHT.OWN + base.OWN_FIELDS
    with pytest.raises(ValueError, match="more than"):
        base.own_fields("TooMany", *[f"F{k}" for k in range(base.OWN_FIELDS + 1)])


def test_the_scene_model_and_sdl_take_their_kinds_from_the_registry():
    assert LIGHT_DEFAULTS == {cls.name: cls.defaults for cls in lights.LIGHT_TYPES}
    for keyword, cls in lights.BY_KEYWORD.items():
        assert callable(getattr(LightRules, f"light_{keyword}"))
        scene = parse_text(f"light_source {{ <0, 5, 0>, color rgb 1 {keyword} point_at <0, 0, 0> }}")
        light = scene.lights[0]
        assert light.kind == cls.name and light.parallel == cls.parallel
        assert (light.radius, light.falloff) == cls.defaults


def _lights():
    return [PointLight((1, 4, -3)), PointLight((0, 5, 0), fade_distance=2.0, fade_power=2.0),
            PointLight((2, 6, -2), parallel=True, point_at=(0, 0, 0)),
            PointLight((2, 6, -2), kind="spot", parallel=True, point_at=(0, 0, 0), tightness=3, fade_distance=3,
                       fade_power=1),
            PointLight((0, 6, 0), kind="spot", point_at=(0, 0, 0), radius=20, falloff=35, tightness=5),
            PointLight((0, 6, 0), kind="cylinder", point_at=(0.5, 0, 0), radius=1, falloff=2.5, tightness=2),
            PointLight((0, 6, 0), kind="cylinder", point_at=(0.5, 0, 0), falloff=2.5, fade_distance=4, fade_power=2),
            PointLight((1, 3, 2), area=AreaLight((1, 0, 0), (0, 0, 1), 4, 3))]


def test_the_compiled_dispatch_is_its_plain_python_bit_for_bit():
    """``toward_light`` run as the plain Python it is written in equals the compiled kernels'."""
    ls = _lights()
    position, spec = np.array([li.location for li in ls]), lights.light_specs(ls)
    p = np.random.default_rng(7).uniform(-4, 4, (300, 3))
    l, depth, att = L.lights_toward(position, spec, p)
    for k in range(len(ls)):
        for r in range(len(p)):
            want = light_dispatch.toward_light(position, spec, k, *p[r])
            assert (l[k, r, 0], l[k, r, 1], l[k, r, 2], depth[k, r], att[k, r]) == want, (k, r)
    assert (att[4] > 0).any() and (att[4] == 0).any() and (att[5] > 0).any() and (att[5] == 0).any()
    assert compiled.get() is not None


def test_attenuates_marks_the_lights_whose_light_varies():
    """The whole-tree kernel skips the points such a light leaves dark: every type but the point,
    and any light made parallel or fading."""
    spec = lights.light_specs(_lights())
    assert list(spec[:, base.LIGHT.ATTENUATES]) == [0, 1, 1, 1, 1, 1, 1, 0]
    assert list(spec[:, base.LIGHT.AREA]) == [0] * 7 + [1]


def test_the_light_types_are_kernel_sources():
    """A change to a light type's module makes a stale build, never one loaded for other sources."""
    names = {p.relative_to(compiled.TRACER).as_posix() for p in compiled.sources()}
    assert {f"lights/{cls.kernels.__name__.rsplit('.', 1)[1]}.py" for cls in lights.LIGHT_TYPES} <= names
    assert {"lights/base.py", "lights/__init__.py", "lights/parallel.py", "lights/fading.py", "lights/area.py",
            "compiled/kernels/lights.py", "compiled/kernels/generated.py", "compiled/fields.py"} <= names
