"""Subsurface light transport (tracer/subsurface): POV-Ray 3.7's dipole, its numbers, its SDL, and
images compared with POV-Ray's."""
import math
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from compare.quality import at_quality
from sdl import parse_text
import tracer.shapes.blob as blob_module
from tracer.prepared_scene import PreparedScene
from tracer.refusals import Unsupported
from tracer.subsurface import dipole
from tracer.subsurface.samples import TABLE_SIZE, Draws, directions, doubles

from oracles.subsurface import reduced_albedo_by_bisection

SCENES = Path(__file__).resolve().parent.parent / "scenes"
SSLT = ("#version 3.7;\nglobal_settings { mm_per_unit 20 subsurface { samples 20, 5 } }\n"
        "camera { location <0, 1, -4> look_at 0 }\nlight_source { <-3, 5, -4> rgb 1 }\n")
WAX = "sphere { 0, 1 pigment { rgb <0.8, 0.5, 0.1> } finish { subsurface { translucency <2, 1, 0.5> } } }\n"


@pytest.mark.parametrize("ior", [1.0, 1.3, 1.45, 1.5, 2.4])
def test_reduced_albedo_table_solves_the_uniform_reflectance(ior):
    """Each tabulated albedo gives its diffuse reflectance (POV-Ray's regula falsi, against bisection)."""
    table = dipole.albedo_table(ior)
    assert table.dtype == np.float32 and table[0] == 0.0 and table[-1] == 1.0
    for i in (1, 7, 30, 50, 77, 99):
        assert table[i] == pytest.approx(reduced_albedo_by_bisection(ior, i / dipole.ALBEDO_SAMPLES), rel=1e-6)
    assert np.all(np.diff(table) > 0)


def test_reduced_albedo_interpolates_between_table_entries():
    table = dipole.albedo_table(1.5).astype(float)
    got = dipole.reduced_albedo(1.5, np.array([0.0, 0.255, 0.5, 1.0, 1.7]))
    assert got == pytest.approx([0.0, 0.5 * table[25] + 0.5 * table[26], table[50], 1.0, 1.0])


@pytest.mark.parametrize("eta", [1.0, 1.33, 1.5, 2.0])
def test_transmittance_is_fresnels(eta):
    """1 - F by the closed form equals the textbook sine and tangent form."""
    phi = np.linspace(0.05, 1.5, 20)
    theta = np.arcsin(np.sin(phi) / eta)
    textbook = 1 - 0.5 * (np.sin(phi - theta) ** 2 / np.sin(phi + theta) ** 2
                          + np.tan(phi - theta) ** 2 / np.tan(phi + theta) ** 2) if eta != 1.0 else np.ones_like(phi)
    assert dipole.transmittance(np.cos(phi), eta) == pytest.approx(textbook, abs=1e-12)


def test_fresnel_diffuse_reflectance_is_povrays_approximation():
    assert dipole.fresnel_diffuse_reflectance(1.0) == 0.0
    assert dipole.fresnel_diffuse_reflectance(1.5) == pytest.approx(((1 - 1 / 1.5) + 3 * (1 - 1 / 1.5) ** 4.5) / 4)
    assert dipole.fresnel_diffuse_reflectance(0.8) == pytest.approx(0.64 - 0.8 ** 2.25)


def test_coefficients_from_albedo_and_translucency():
    s, t, a, tr = dipole.coefficients(np.array([0.5, 0.9, 0.99]), np.array([2.0, 1.0, 0.5]))
    assert s == pytest.approx([0.5, 1.0, 2.0])
    assert t == pytest.approx([1.0, 1 / 0.9, 2 / 0.99])
    assert a == pytest.approx(t - s) and tr == pytest.approx(np.sqrt(3 * a * t))


def test_dipole_falls_off_with_distance():
    d = dipole.diffuse_term(np.array([0.0, 1.0, 4.0, 100.0]), 1.0, 1.0, 1.0, 0.05, 1.3)
    assert np.all(np.diff(d) < 0) and d[-1] > 0


def test_halton_directions_are_povrays():
    """Index 0 is the Halton point of POV-Ray's index 1: x = 2 * 1/2 - 1, angle 2 pi / 3 round x."""
    v = directions()
    assert v.shape == (TABLE_SIZE, 3)
    assert v[0] == pytest.approx([0.0, math.cos(2 * math.pi / 3), math.sin(2 * math.pi / 3)])
    assert v[1] == pytest.approx([-0.5, math.sqrt(0.75) * math.cos(4 * math.pi / 3), math.sqrt(0.75) * math.sin(4 * math.pi / 3)])
    assert np.linalg.norm(v, axis=1) == pytest.approx(np.ones(TABLE_SIZE))
    assert np.abs(v.mean(axis=0)).max() < 1e-3          # spread evenly over the sphere


def test_random_doubles_start_after_the_legacy_fix():
    """mt19937's first words with the default seed are 3499211612, 581869302: the first is skipped,
    and comes last in the cycle."""
    r = doubles()
    assert r[0] == 581869302 / 2 ** 32 and r[-1] == 3499211612 / 2 ** 32
    assert len(r) == TABLE_SIZE and 0 <= r.min() and r.max() < 1


def test_draws_cycle_per_kind_and_depth():
    draws = Draws()
    assert list(draws.take("direction", 0, 3)) == [0, 1, 2]
    assert list(draws.take("direction", 1, 2)) == [0, 1]
    assert list(draws.take("double", 0, 2)) == [0, 1]
    assert draws.take("direction", 0, TABLE_SIZE)[-3:].tolist() == [0, 1, 2]      # (from 3, round again)


def test_the_sdl_of_the_blocks():
    scene = parse_text(SSLT.replace("samples 20, 5", "samples 20.7, 5 radiosity on")
                       + "sphere { 0, 1 finish { diffuse albedo 0.6 brilliance 3 "
                         "subsurface { translucency <1, 2, 3> anisotropy 0.5 } } }\n"
                       + "sphere { x, 1 finish { subsurface { translucency 0.5 } } }\n")
    s = scene.settings
    assert s.mm_per_unit == 20 and (s.subsurface.samples_diffuse, s.subsurface.samples_single) == (20, 5)
    assert s.subsurface.radiosity
    f = scene.objects[0].texture.finish
    assert list(f.subsurface_translucency) == [1, 2, 3] and list(f.subsurface_anisotropy) == [0.5] * 3
    assert f.raw_diffuse == 0.6 and f.diffuse == pytest.approx(1.2)      # the albedo leaves the raw value
    assert list(scene.objects[1].texture.finish.subsurface_translucency) == [0.5] * 3


def test_without_the_global_block_a_subsurface_finish_is_diffuse():
    scene = parse_text(SSLT.replace("mm_per_unit 20 subsurface { samples 20, 5 }", "") + WAX)
    assert PreparedScene(scene).subsurface is None


def test_below_quality_9_there_is_no_subsurface_light():
    scene = parse_text(SSLT + WAX)
    assert PreparedScene(scene).subsurface is not None
    assert at_quality(scene, 8).settings.subsurface is None


@pytest.mark.parametrize("extra, message", [
    ("global_settings { photons { count 100 } }", "photons together with subsurface"),
    ("light_source { 5*y rgb 1 area_light x, z, 2, 2 }", "area lights together with subsurface"),
    ("global_settings { radiosity { subsurface on } }", "radiosity { subsurface on }"),
    ("global_settings { radiosity { } subsurface { radiosity on } }", "subsurface { radiosity on } } with radiosity"),
])
def test_combinations_not_traced_yet_are_refused_by_name(extra, message):
    with pytest.raises(Unsupported, match=message.replace("{", r"\{").replace("}", r"\}")):
        PreparedScene(parse_text(SSLT + WAX + extra + "\n"))


@pytest.mark.povray
@pytest.mark.parametrize("scene", ["140_subsurface_sphere", "141_subsurface_backlit", "143_subsurface_mirrors"])
def test_subsurface_scenes_match_povray_to_the_pixel_at_160x120(render_both, scene):
    """With one render thread (the scenes' +WT1) POV-Ray's samples are deterministic and povc draws the
    same ones at the same shadings: 99.97%, 99.93% and 100% of pixels within 2/255 (POV-Ray's own +WT1
    and +WT2 images of 140 agree on 88.6%, of 143 on 59.8%, at 80x60)."""
    reference, ours = render_both(SCENES / f"{scene}.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


SHALLOW = SSLT.replace("samples 20, 5", "samples 30, 6") + """
plane { y, -1 pigment { rgb 0.5 } }
sphere { 0, 1 pigment { rgb <0.7, 0.75, 0.8> } finish { diffuse 0.9 subsurface { translucency <0.05, 0.1, 0.2> } }
  interior { ior 1.3 } }
box { <1.2, -1, -0.5>, <2.2, 0, 0.5> texture { pigment { rgb 0.9 } finish { subsurface { translucency 3 } } }
  texture { pigment { rgbt <0.2, 0.4, 0.9, 0.6> } finish { diffuse albedo 0.5 brilliance 2 subsurface { translucency 1 } } }
  interior { ior 1.6 } }
"""


@pytest.mark.povray
def test_short_and_long_paths_layers_and_albedo_match_povray(render_both, tmp_path):
    """A short mean free path (the base point close under the surface), a layered texture whose top
    layer is partly clear and scatters too (its raw diffuse, not the albedo-scaled one, picks the
    reduced albedo), the default single-thread order: 99.5% or more within 2/255 at 160x120."""
    path = tmp_path / "shallow.pov"
    path.write_text("// povc: options=\"+WT1\"\n" + SHALLOW)
    reference, ours = render_both(path, 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


def test_a_blob_keeps_every_crossing_of_a_subsurface_ray():
    """POV-Ray's blobs drop crossings nearer than their depth tolerance (0.01) except on subsurface rays
    (searched from 0): single scattering's rays toward the light start that close below the surface."""
    blob = parse_text("blob { threshold 0.5 sphere { 0, 1, 1 } }").objects[0]
    par, scratch = blob.parameter_row(), np.empty(64)
    radius = math.sqrt(1 - math.sqrt(0.5))                  # where the field is the threshold
    o, d = (radius - 0.004, 0.0, 0.0), (1.0, 0.0, 0.0)
    t_subsurface, _ = blob_module.first(par, 0, *o, *d, 0.0, np.inf, scratch)
    t_other, _ = blob_module.first(par, 0, *o, *d, 1e-6, np.inf, scratch)
    assert t_subsurface == pytest.approx(0.004, rel=1e-6)
    assert not t_other < 0.01


@pytest.mark.povray
def test_a_cylinder_blob_with_one_sample_matches_povray(render_both, tmp_path):
    """One diffuse and one single-scattering sample a hit (every number drawn shows): a blob's subsurface
    rays toward the light from just below its surface find it there (94.8% of pixels within 2/255 while
    they did not, 100% since, 80x60: numba's pure-Python run, the compiled kernels not rebuilt yet)."""
    path = tmp_path / "candle.pov"
    path.write_text('// povc: options="+WT1"\n' + SSLT.replace("samples 20, 5", "samples 1, 1")
                    .replace("mm_per_unit 20", "mm_per_unit 40")
                    + "blob { threshold 0.5 cylinder { 0, 2*y, 1, 1 } pigment { rgb <0.8, 0.5, 0.01> }"
                      " finish { diffuse 0.6 specular 0.6 roughness 0.1 subsurface { translucency <2.5, 1.5, 0.5> } }"
                      " interior { ior 1.45 } translate -y }\n")
    reference, ours = render_both(path, 80, 60)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


DISTRIBUTION = Path("/usr/share/povray-3.7/scenes/subsurface/subsurface.pov")


@pytest.mark.povray
@pytest.mark.skipif(not DISTRIBUTION.is_file(), reason="POV-Ray's distribution scenes are not installed")
def test_the_distribution_candle_matches_povray(render_both, tmp_path):
    """POV-Ray's scenes/subsurface/subsurface.pov (400 and 40 samples, a blob candle, a marble floor of
    two subsurface textures with Fresnel reflection, a chrome sphere), one render thread, at 80x60.

    Measured: POV-Ray's own +WT1 and +WT2 images agree on 91.06% of pixels within 2/255, the threshold
    here (POV-Ray's spread).  povc with one render thread: 83.0% while its blobs dropped the near
    crossings of subsurface rays; with them kept (numba's pure-Python run, the compiled kernels not
    rebuilt yet), the candle alone 100% at 40x30 and the whole scene 99.67% at 40x30, where POV-Ray's
    +WT1 and +WT2 agree on 99.75%."""
    path = tmp_path / "subsurface.pov"
    path.write_text('// povc: options="+WT1"\n' + DISTRIBUTION.read_text())
    reference, ours = render_both(path, 80, 60)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 91.0, m
