"""Finishes beyond the plain terms (tracer/compiled/kernels/finish.py, sdl/compiler/textures.py):
variable and Fresnel reflection, metallic reflection, the reflection exponent, conserve_energy,
iridescence, albedo and crand, against formulas written here and against POV-Ray 3.7.
"""
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from compare.options import RenderOptions
from compare.povc import render_uint8
from compare.povray import render_reference
from sdl import parse_text
from sdl.errors import SceneError
from tracer import paths, render
from tracer.prepared_scene import PreparedScene
from tracer.compiled.kernels.finish import metallic_fresnel, reflectivity
from tracer.compiled.layout import FINISH, table_row

SCENES = Path(__file__).resolve().parent.parent / "scenes"


def _finish_table(low, high, falloff=1.0, fresnel=False):
    row = table_row(FINISH, REFLECTION_MIN=low, FALLOFF=falloff, FRESNEL=float(fresnel), EXPONENT=1.0,
                    METALLIC_REFLECTION=0.0, CONSERVE_ENERGY=0.0, CRAND=0.0, IRID=0.0, IRID_THICKNESS=0.0,
                    IRID_TURBULENCE=0.0)
    return row[None, :], np.broadcast_to(np.asarray(high, float), (1, 3)).copy()


def _fresnel_oracle(cos_i, n):
    """Unpolarised reflectance of a dielectric of relative index n, from Snell's law (s and p waves)."""
    sin_t = np.sqrt(max(0.0, 1.0 - cos_i ** 2)) / n
    if sin_t >= 1.0:
        return 1.0
    cos_t = np.sqrt(1.0 - sin_t ** 2)
    rs = (cos_i - n * cos_t) / (cos_i + n * cos_t)
    rp = (n * cos_i - cos_t) / (n * cos_i + cos_t)
    return 0.5 * (rs ** 2 + rp ** 2)


@pytest.mark.parametrize("n", [1.33, 1.5, 2.4, 1 / 1.5])
def test_fresnel_reflection_is_the_dielectric_reflectance(n):
    finish, high = _finish_table(0.0, 1.0, fresnel=True)
    for cos in np.linspace(0.02, 1.0, 25):
        r, _, _, factor = reflectivity(finish, high, 0, cos, n)
        assert r == pytest.approx(_fresnel_oracle(cos, n), abs=1e-9)
        assert factor == r


def test_fresnel_blends_between_min_and_max():
    finish, high = _finish_table(0.1, 0.7, fresnel=True)
    r, _, _, _ = reflectivity(finish, high, 0, 0.5, 1.5)
    f = _fresnel_oracle(0.5, 1.5)
    assert r == pytest.approx(f * 0.7 + (1 - f) * 0.1)


def test_variable_reflection_falls_off_from_max_at_grazing_to_min_facing():
    finish, high = _finish_table(0.05, 0.6, falloff=2.0)
    facing, _, _, factor = reflectivity(finish, high, 0, 1.0, 1.0)
    grazing, _, _, _ = reflectivity(finish, high, 0, 0.0, 1.0)
    half, _, _, _ = reflectivity(finish, high, 0, 0.5, 1.0)
    assert (facing, grazing) == (pytest.approx(0.05), pytest.approx(0.6))
    assert half == pytest.approx(0.25 * 0.6 + 0.75 * 0.05)
    assert factor == pytest.approx(0.6)      # the ray's weight: the larger of min and max


def test_metallic_fresnel_is_zero_facing_and_one_at_grazing():
    assert metallic_fresnel(1.0) == pytest.approx(0.0, abs=1e-3)
    assert metallic_fresnel(0.0) == pytest.approx(1.0)


def _finish_of(block):
    scene = parse_text("camera { location -5*z look_at 0 } light_source { <0, 5, -5> color 1 }\n"
                       f"sphere {{ 0, 1 pigment {{ color rgb 1 }} finish {{ {block} }} }}")
    return scene.objects[0].texture.finish


def test_reflection_syntax_as_povray_reads_it():
    f = _finish_of("reflection { 0.2, 0.8 falloff 3 exponent 2 metallic 0.5 }")
    assert np.allclose(f.reflection_low, 0.2) and np.allclose(f.reflection, 0.8)
    assert (f.reflection_falloff, f.reflection_exponent, f.reflection_metallic, f.fresnel) == (3.0, 2.0, 0.5, False)
    one = _finish_of("reflection { 0.6 fresnel }")      # one colour with fresnel: from none to it
    assert np.allclose(one.reflection_low, 0.0) and np.allclose(one.reflection, 0.6) and one.fresnel
    old = _finish_of("reflection { 0.3, 0.9 } reflection 0.4")     # the old syntax: one colour everywhere
    assert np.allclose(old.reflection_low, 0.4) and np.allclose(old.reflection, 0.4)
    assert _finish_of("reflection_exponent 4").reflection_exponent == 4.0


def test_albedo_rescales_once_the_finish_is_read():
    f = _finish_of("diffuse albedo 0.6 brilliance 3 phong albedo 0.5 phong_size 9 specular albedo 0.3 roughness 0.02")
    assert f.diffuse == pytest.approx(0.6 * 2.0)
    assert f.phong == pytest.approx(0.5 * 5.0)
    r = 1 / 0.02
    assert f.specular == pytest.approx(0.3 * (r + 2) / (4 * (2 - 2 ** (-r / 2))))
    plain = _finish_of("diffuse 0.6 brilliance 3")
    assert plain.diffuse == pytest.approx(0.6)


def test_irid_and_crand_and_conserve_energy_are_read():
    f = _finish_of("irid { 0.3 thickness 0.4 turbulence <0.2, 0, 0> } crand 0.1 conserve_energy")
    assert (f.irid, f.irid_thickness, f.irid_turbulence, f.crand, f.conserve_energy) == (0.3, 0.4, 0.2, 0.1, True)


@pytest.mark.parametrize("block, message", [
    ("reflection { 0.5 fresnel 2 }", "fresnel must be true or false"),
    ("reflection { 0.5 exponent 0 }", "exponent of 0"),
])
def test_bad_finishes_are_refused_with_their_place(block, message):
    with pytest.raises(SceneError, match=message) as info:
        _finish_of(block)
    assert ":2:" in str(info.value)


def test_the_numpy_stages_shade_finishes_as_the_kernels_do(monkeypatch):
    """Both paths run the same finish kernels: with and without ``trace_paths``, the same image
    (scene 68 without its reflection exponents, which only numpy traces)."""
    text = (SCENES / "68_finishes.pov").read_text().replace(" exponent 2", "").replace(" reflection_exponent 0.5", "")
    assert paths.supports(PreparedScene(parse_text(text, width=48, height=36)))
    whole, _ = render(parse_text(text, width=48, height=36), 48, 36)
    monkeypatch.setenv("POVC_KERNELS", "hits")         # the numpy stages, the kernels for hits only
    staged, _ = render(parse_text(text, width=48, height=36), 48, 36)
    assert np.allclose(whole, staged, atol=1e-9) and whole.std() > 0.05


def test_finishes_match_povray_at_320x240(render_both):
    reference, ours = render_both(SCENES / "68_finishes.pov", 320, 240)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


CRAND_SCENE = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -5> look_at 0 right 4*x up 3*y }
light_source { <0, 0, -20> color rgb 1 }
plane { -z, 0 pigment { color rgb <0.8, 0.6, 0.4> } finish { ambient 0.1 diffuse 0.8 crand 0.3 } }
"""


def test_crand_matches_povray_statistically(tmp_path):
    """crand darkens each pixel by a random share of up to crand of its diffuse light. POV-Ray's
    random sequence depends on the order its threads shade pixels in, so only its statistics can
    match: the mean and the spread of the noise must agree with POV-Ray's (a flat wall, one light),
    and povc's pixels differ from POV-Ray's as two independent draws of the noise do: as POV-Ray's
    neighbouring pixels differ from each other (the wall's shading varies far more slowly).  (Two
    POV-Ray runs with one and two threads share part of their sequence, by a share that changes
    from run to run: no steady measure of its spread.)"""
    path = tmp_path / "crand.pov"
    path.write_text(CRAND_SCENE)
    one = render_reference(path, RenderOptions(width=160, height=120, extra=("+WT1",))).image.astype(float)
    ours, _ = render_uint8(path, RenderOptions(width=160, height=120))
    ours = ours.astype(float)
    for channel in range(3):
        assert abs(ours[..., channel].mean() - one[..., channel].mean()) < 1.0      # 1/255 in the mean
        assert ours[..., channel].std() == pytest.approx(one[..., channel].std(), rel=0.1)
    independent = np.abs(one[:, 1:] - one[:, :-1]).mean()
    assert independent > 1.0, "POV-Ray's crand should make neighbouring pixels differ"
    assert np.abs(ours - one).mean() < 1.5 * independent
