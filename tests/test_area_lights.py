"""Area lights (tracer/compiled/kernels/area_lights.py, sdl/compiler/lights.py).

The soft shadow of a sphere on a white floor, seen from above by an orthographic camera,
must be, pixel for pixel, the share of the grid POV-Ray's sampling finds unblocked (the
oracle in tests/oracles/area_light.py, its recursion as POV-Ray writes it), for full,
adaptive and circular grids; the rest of the lighting is the centre's, as for a point light.
"""
import re
from pathlib import Path

import numpy as np
import pytest

from sdl import load_scene
from sdl.errors import SceneError
from tracer import AreaLight, Camera, Finish, PointLight, Scene, Solid, Texture, render
from tracer.shapes import Plane, Sphere

from jitter_spread import spreads
from oracles.area_light import area_light_fraction

CENTRE = np.array([0.3, 4.0, -0.2])
SPHERES = [(np.array([0.0, 1.0, 0.0]), 0.7)]


def _scene(area):
    camera = Camera(location=np.array([0.0, 10.0, 0.0]), direction=np.array([0.0, -1.0, 0.0]),
                    up=np.array([0.0, 0.0, 4.0]), right=np.array([4.0, 0.0, 0.0]), orthographic=True)
    scene = Scene(camera=camera)
    matte = Finish(ambient=np.zeros(3), diffuse=1.0)
    scene.add(Plane((0, 1, 0), 0.0, texture=Texture(Solid((1, 1, 1)), matte)))
    for centre, radius in SPHERES:
        scene.add(Sphere(centre, radius, texture=Texture(Solid((1, 1, 1)), matte)))
    scene.lights.append(PointLight(CENTRE, (1, 1, 1), area=area))
    return scene


@pytest.mark.parametrize("options", [dict(size1=5, size2=5), dict(size1=9, size2=9, adaptive=0),
                                     dict(size1=8, size2=4, adaptive=1), dict(size1=7, size2=7, adaptive=0,
                                                                               circular=True)])
def test_soft_shadows_are_povrays_sampling_of_the_grid(options):
    area = AreaLight((2.0, 0, 0), (0, 0, 1.5), **options)
    image, _ = render(_scene(area), 40, 40)
    # the floor's pixels: their points, the light at the centre, the shadow's share
    js, iss = np.mgrid[0:40, 0:40]
    x = ((iss + 0.5) / 40 - 0.5) * 4.0
    z = (0.5 - (js + 0.5) / 40) * 4.0
    floor = (x - SPHERES[0][0][0]) ** 2 + (z - SPHERES[0][0][2]) ** 2 > SPHERES[0][1] ** 2 + 0.01
    want = np.zeros((40, 40))
    for j, i in zip(*np.nonzero(floor)):
        p = np.array([x[j, i], 0.0, z[j, i]])
        to_light = CENTRE - p
        cos = to_light[1] / np.linalg.norm(to_light)
        share = area_light_fraction(p, CENTRE, area.axis1, area.axis2, area.size1, area.size2, area.adaptive,
                                    SPHERES, area.circular)
        want[j, i] = cos * share
    got = image[..., 0]
    assert np.allclose(got[floor], want[floor], atol=1e-9)
    soft = floor & (want > 0.05) & (want < 0.9 * want.max())
    assert soft.sum() > 20, "the shadow should have a penumbra"


def test_area_light_syntax_and_povrays_rules(tmp_path, capsys):
    path = tmp_path / "a.pov"
    path.write_text("light_source { <0, 5, 0> color rgb 1 area_light x, z, 4, 4 adaptive 1 jitter orient }")
    (light,) = load_scene(str(path), width=8, height=6).lights
    area = light.area
    assert (area.size1, area.size2, area.adaptive, area.jitter, area.orient, area.circular) == (4, 4, 1, True,
                                                                                                 True, True)
    assert "now circular" in capsys.readouterr().err
    path.write_text("light_source { <0, 5, 0> color rgb 1 area_light x, z, 0, 4 }")
    with pytest.raises(SceneError, match="Area size must be greater than zero"):
        load_scene(str(path), width=8, height=6)
    path.write_text("light_source { <0, 5, 0> color rgb 1 jitter }")
    load_scene(str(path), width=8, height=6)
    assert "jitter only affects area_light" in capsys.readouterr().err


def test_a_transformed_area_light_turns_its_axes():
    from tracer import Transform
    light = PointLight((1, 2, 3), (1, 1, 1), area=AreaLight((1, 0, 0), (0, 0, 2), 3, 3))
    moved = light.transformed(Transform.rotate((0, 90, 0)).then(Transform.translate((5, 0, 0))))
    assert np.allclose(moved.area.axis1, (0, 0, -1)) and np.allclose(moved.area.axis2, (2, 0, 0))


def test_the_numpy_stages_sample_area_lights_as_the_kernels_do(monkeypatch):
    """The same rounds (the kernels' area_tasks, area_requests, area_regions) around each path's own
    shadow rays: with and without ``trace_paths``, the same image."""
    area = AreaLight((2.0, 0, 0.5), (0, 0.3, 1.5), 6, 5, adaptive=1, circular=True, orient=True)
    scene = _scene(area)
    whole, _ = render(scene, 32, 32)
    monkeypatch.setenv("POVC_KERNELS", "hits")         # the numpy stages, the kernels for hits only
    staged, _ = render(_scene(area), 32, 32)
    assert np.allclose(whole, staged, atol=1e-12) and whole.std() > 0.05


LIGHTS = Path("/usr/share/povray-3.7/scenes/lights")


@pytest.mark.parametrize("name, noise", [("orient", ()), ("shadows", ("crand 0.015",))])
def test_distribution_scenes_without_jitter_match_povray(render_both, tmp_path, name, noise):
    """lights/orient.pov (circular oriented 4 x 4, adaptive 2) and lights/shadows.pov (9 x 9,
    adaptive 1, light through a filtering box) with ``jitter`` taken out, and shadows.pov's
    ``crand`` (random too): POV-Ray's deterministic grid sampling, to the pixel. As distributed
    (jitter), they are POV-Ray's within its own spread (the test below)."""
    scene = LIGHTS / f"{name}.pov"
    if not scene.exists():
        pytest.skip("POV-Ray's distribution scenes are not installed")
    text = re.sub(r"\bjitter\b", "", scene.read_text())
    for words in noise:
        assert words in text
        text = text.replace(words, "")
    copy = tmp_path / f"{name}_unjittered.pov"
    copy.write_text(text)
    reference, ours = render_both(copy, 160, 120)
    assert (np.abs(reference.astype(int) - ours.astype(int)).max(axis=2) <= 2).mean() >= 0.995


def test_jittered_area_lights_stay_within_povrays_own_spread(povray):
    """lights/arealit1.pov as distributed (3 x 3, 5 x 5 and 17 x 17 jittered spotlights). POV-Ray
    draws the jitter from each render thread's running random sequence, povc from a hash of the
    point: measured at 160x120, POV-Ray +WT1 against +WT2 FLIP 0.0061, beyond 8/255 2.2%; povc
    against them 0.0057-0.0059 and 2.1%-2.3%."""
    scene = LIGHTS / "arealit1.pov"
    if not scene.exists():
        pytest.skip("POV-Ray's distribution scenes are not installed")
    s = spreads(scene, 160, 120)
    assert s["povc"][0] <= 1.5 * s["povray"][0] and s["povc"][1] <= 1.5 * s["povray"][1], s


def test_parallel_and_cylinder_area_lights_match_povray(render_both):
    """tests/data/parallel_area_lights.pov: the grid points' rays parallel to their own axes (it
    differs from the same lights without area_light on 4.3% of the pixels)."""
    data = Path(__file__).resolve().parent / "data" / "parallel_area_lights.pov"
    reference, ours = render_both(data, 160, 120)
    assert (np.abs(reference.astype(int) - ours.astype(int)).max(axis=2) <= 2).mean() >= 0.995
