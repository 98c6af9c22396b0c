"""normal { bumps | dents | wrinkles }: the perturbation, the SDL that makes it, and its errors
(the other normal patterns: test_normal_patterns.py)."""
import numpy as np
import pytest

from sdl import SceneError, parse_text
from tracer import IDENTITY, Transform
from tracer.noise import dnoise, noise
from tracer.normals import Normal, normal_frames, perturb
from tracer.shading_normals import reflect

P = np.array([[0.3, 0.7, -1.2], [2.5, -0.4, 0.9]])
N = np.array([[0.0, 1.0, 0.0], [0.6, 0.0, -0.8]])


def unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def test_bumps_adds_amount_times_dnoise():
    got = perturb(Normal("bumps", 0.7), IDENTITY, N, P)
    assert np.allclose(got, unit(N + 0.7 * dnoise(P[:, 0], P[:, 1], P[:, 2])))


def test_dents_scales_dnoise_by_cubed_noise():
    n3 = noise(P[:, 0], P[:, 1], P[:, 2], 2) ** 3
    got = perturb(Normal("dents", 1.5), IDENTITY, N, P)
    assert np.allclose(got, unit(N + (1.5 * n3)[:, None] * dnoise(P[:, 0], P[:, 1], P[:, 2])))
    # its own noise_generator wins over the scene's
    n3 = noise(P[:, 0], P[:, 1], P[:, 2], 1) ** 3
    got = perturb(Normal("dents", 1.5, noise_generator=1), IDENTITY, N, P, generator=3)
    assert np.allclose(got, unit(N + (1.5 * n3)[:, None] * dnoise(P[:, 0], P[:, 1], P[:, 2])))


def test_wrinkles_sums_ten_octaves_of_absolute_dnoise():
    total = sum(np.abs(dnoise(*(P * 2.0 ** i).T)) / 2.0 ** i for i in range(10))
    got = perturb(Normal("wrinkles"), IDENTITY, N, P)
    assert np.allclose(got, unit(N + 0.5 * total))


def test_default_amount_and_unnormalised_input():
    assert Normal("bumps").amount == 0.5
    got = perturb(Normal("bumps"), IDENTITY, 3.0 * N, P)
    assert np.allclose(got, unit(N + 0.5 * dnoise(*P.T)))


def test_transformed_pattern_goes_through_pattern_space():
    chain = Transform.scale((2.0, 1.0, 0.5)).then(Transform.rotate((0, 30, 0)))
    q = chain.inverse_point(P)
    m = unit(N @ chain.matrix[:3, :3]) + 0.5 * dnoise(*q.T)
    want = unit(unit(m) @ chain.inverse[:3, :3])
    assert np.allclose(perturb(Normal("bumps"), chain, N, q), want)


def test_reflection_fixup_against_the_raw_normal():
    d = unit(np.array([[0.0, -1.0, 1.0], [0.0, -0.2, 1.0]]))
    raw = np.array([[0.0, 1.0, 0.0], [0.0, 1.0, 0.0]])
    # a tilt that would send the second ray below the surface
    n = unit(np.array([[0.0, 1.0, 0.0], [0.0, 1.0, -1.0]]))
    r = reflect(d, n, raw)
    assert np.allclose(r[0], d[0] - 2 * (d[0] @ raw[0]) * raw[0])
    assert (r @ raw[0] >= 0).all()


def scene_of(text):
    return parse_text("#version 3.7;\n" + text)


def test_sdl_normal_as_object_modifier_and_in_texture():
    s = scene_of("sphere { 0, 1 normal { bumps 0.8 scale 0.2 } }")
    nrm = s.objects[0].texture.normal
    assert nrm.kind == "bumps" and nrm.amount == 0.8
    assert np.allclose(nrm.transform.matrix[:3, :3], np.eye(3) * 0.2)
    s = scene_of("sphere { 0, 1 texture { normal { dents bump_size 2 noise_generator 1 } } }")
    nrm = s.objects[0].texture.normal
    assert (nrm.kind, nrm.amount, nrm.noise_generator) == ("dents", 2.0, 1)
    s = scene_of("#declare W = normal { wrinkles }\nsphere { 0, 1 normal { W scale 2 } }")
    nrm = s.objects[0].texture.normal
    assert nrm.kind == "wrinkles" and nrm.amount == 0.5 and nrm.transform.matrix[0, 0] == 2.0


def test_texture_transform_moves_into_the_normal():
    s = scene_of("sphere { 0, 1 texture { normal { bumps } scale 3 pigment { rgb 1 } } }")
    tex = s.objects[0].texture
    full = tex.normal.transform.then(tex.transform)
    assert np.allclose(full.matrix[:3, :3], np.eye(3) * 3)


def test_frames_of_transformed_csg_and_instances():
    s = scene_of("union { sphere { 0, 1 normal { bumps } } translate x }")
    child = s.objects[0].items[0]
    frames = normal_frames(s.objects)
    assert np.allclose(frames[id(child)].matrix[:3, 3], [1, 0, 0])


INSTANCED = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -7> look_at <0, 0, 0> angle 50 }
light_source { <-5, 8, -10> color rgb 1 }
#declare S = sphere { 0, 0.8 pigment { rgb <0.9, 0.8, 0.6> } normal { gradient x 1 scale 0.3 } finish { phong 0.6 } }
#declare U = union { object { S translate -x * 0.9 }
                     box { <0.2, -0.6, -0.6>, <1.4, 0.6, 0.6> pigment { rgb 0.8 } normal { bumps 0.8 scale 0.1 } } }
object { S translate <-2.2, 1, 0> }
object { S rotate 90 * z translate <0, 1, 0> }
object { S scale <1, 0.5, 1> rotate 30 * y translate <2.2, 1, 0> }
object { U rotate 40 * z translate <-1.5, -1.3, 0> }
object { U rotate -30 * y translate <1.5, -1.3, 0> }
"""


def test_each_placement_of_a_shared_object_with_a_normal_gets_its_own_copy():
    s = scene_of("#declare S = sphere { 0, 1 normal { bumps } }\nobject { S translate x }\nobject { S }\n"
                 "#declare P = sphere { 0, 1 pigment { rgb 1 } }\nobject { P translate x }\nobject { P }")
    first, second, plain1, plain2 = s.objects
    assert first.target is not second.target            # each its own frame for the normal
    assert plain1.target is plain2.target               # nothing to tilt: still shared
    frames = normal_frames(s.objects)
    assert np.allclose(frames[id(first.target)].matrix[:3, 3], [1, 0, 0])


def test_instanced_objects_with_normals_match_povray(render_both, tmp_path):
    path = tmp_path / "instanced_normals.pov"
    path.write_text(INSTANCED)
    reference, ours = render_both(path, 160, 120)
    within = np.mean(np.all(np.abs(reference.astype(int) - ours.astype(int)) <= 2, axis=-1)) * 100
    assert within >= 99.5, within
