"""Photons (tracer/photons, sdl/compiler/photons.py): the blocks as read, POV-Ray's random numbers and
packing, the photons shot, and images against POV-Ray.

POV-Ray measured against itself (160x120, POV-Ray 3.7.0, this machine):
* one light and one target (GLASS below): +WT1, +WT2 and a second +WT1 give identical images,
  with and without jitter: POV-Ray's photons are deterministic there, so povc must match as any
  deterministic feature does.
* two targets (scenes/75_photons.pov): each light-target combination is shot on one of POV-Ray's
  threads, each thread drawing from a fresh copy of the random table.  +WT2 and +WT4 agree to the
  pixel and povc (a fresh copy per combination) agrees with them (99.95%); +WT1 (one thread goes on
  drawing for the second target) differs from +WT2 by 0.125% of pixels beyond 2/255.  Without an
  explicit gather radius, POV-Ray estimates it by sampling photons at C rand() indices into its
  kd-tree, whose order depends on which thread shot what: +WT1 against +WT2 then agree on 98.2% of
  pixels only, so the project scene sets its radius.
"""
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import load_scene
from sdl.errors import SceneError
from tracer.photons.photon_map import packed_colors, packed_directions
from tracer.photons.random import CRandom, ShootingRandom, shooting_table
from tracer.photons.settings import PhotonFlags

SCENES = Path(__file__).resolve().parent.parent / "scenes"
GLASS = """#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.02 } }
camera { location <0, 3, -5> look_at <0, 0.5, 0> angle 40 }
light_source { <4, 8, -3> color rgb 1 }
plane { y, 0 pigment { color rgb <0.9, 0.85, 0.8> } finish { diffuse 0.8 ambient 0.1 } }
sphere { <0, 1, 0>, 1
  pigment { color rgbf <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0 phong 0.8 }
  interior { ior 1.5 }
  photons { target refraction on reflection off }
}
"""


def _load(tmp_path, text):
    path = tmp_path / "scene.pov"
    path.write_text(text)
    return load_scene(path)


def test_the_blocks_are_read_with_povray_defaults(tmp_path):
    scene = _load(tmp_path, """global_settings { photons { count 20000 gather 10, 50 jitter 0 autostop 0.2
        expand_thresholds 0.1, 30 max_trace_level 7 radius 0.3, 2 } }
        light_source { <0, 5, 0> color rgb 1 photons { refraction on reflection off } }
        sphere { 0, 1 photons { target 0.5 refraction on collect off } }""")
    s = scene.settings.photons
    assert (s.count, s.min_gather, s.max_gather, s.jitter, s.autostop) == (20000, 10, 50, 0.0, 0.2)
    assert (s.expand_tolerance, s.expand_min, s.max_trace_level, s.radius, s.radius_multiplier) == (0.1, 30, 7, 0.3, 2)
    assert scene.lights[0].photons == PhotonFlags(refraction=True, reflection=False)
    assert scene.objects[0].photons == PhotonFlags(target=0.5, refraction=True, collect=False)
    default = _load(tmp_path, "global_settings { photons { spacing 0.1 } }").settings.photons
    assert (default.min_gather, default.max_gather, default.jitter, default.autostop) == (20, 100, 0.4, 0.5)
    assert (default.expand_tolerance, default.expand_min, default.radius) == (0.2, 35, -1.0)


def test_flags_merge_as_povray_merges_them():
    """Photons reflect or refract where the object says on and the light not off, or the light on
    and the object not off."""
    light_on, light_off, unset = PhotonFlags(refraction=True), PhotonFlags(refraction=False), PhotonFlags()
    assert PhotonFlags(refraction=True).refracts(unset) and not PhotonFlags(refraction=True).refracts(light_off)
    assert unset.refracts(light_on) and not PhotonFlags(refraction=False).refracts(light_on)
    assert not unset.refracts(unset)


def test_gather_zero_turns_photons_off(tmp_path):
    assert _load(tmp_path, "global_settings { photons { spacing 0.1 gather 0, 0 } }").settings.photons is None


@pytest.mark.parametrize("block, message", [
    ("photons { spacing 0.1 gather 30, 20 }", "min_gather_count must be less than max_gather_count."),
    ("photons { spacing 0.1 media -1 }", "max media steps must be non-negative."),
    ("photons { spacing 0.1 load_file \"p.ph\" }", "cannot find photon map file 'p.ph'"),
    ("photons { spacing -1 }", "spacing } must be greater than zero"),
])
def test_bad_or_unsupported_settings_are_reported_at_their_place(tmp_path, block, message):
    with pytest.raises(SceneError) as e:
        _load(tmp_path, f"global_settings {{\n {block} }}")
    assert message in str(e.value) and "scene.pov:2:" in str(e.value)


def test_random_numbers_are_povrays():
    """The shooting table is boost's mt19937 (default seed) over 2**32; the radius estimate uses
    glibc's rand() seeded with 1 (its first outputs are well known)."""
    assert shooting_table()[0] == 3499211612 / 2 ** 32
    r = ShootingRandom()
    assert r.next() == shooting_table()[1]              # the generator starts at the second entry
    assert np.array_equal(r.take(3), shooting_table()[2:5])
    c = CRandom(1)
    assert [c.next() for _ in range(3)] == [1804289383, 846930886, 1681692777]


def test_photons_are_packed_as_povray_packs_them():
    """Colours: 8-bit mantissas over a shared exponent (a colour comes back within 1/256 of its
    brightest part); directions: theta and phi in steps of pi / 127."""
    color = np.array([[0.3, 0.2, 0.1], [1e-3, 5e-4, 0.0], [0.0, 0.0, 0.0]])
    packed = packed_colors(color)
    assert np.all(packed <= color + 1e-12) and np.all(color - packed <= color.max(axis=1, keepdims=True) / 128)
    assert packed[1, 2] == 0 and not packed[2].any()
    d = np.array([[0.0, 1.0, 0.0], [0.6, -0.8, 0.0], [0.0, 0.0, -1.0]])
    back = packed_directions(d)
    assert np.allclose(np.linalg.norm(back, axis=1), 1.0)
    assert np.all(np.einsum("ij,ij->i", back, d) > np.cos(2 * np.pi / 127))


def test_povc_stores_the_photons_povray_stores(tmp_path):
    """POV-Ray 3.7.0 reports "Surface photons stored: 15575" for GLASS (and 8322 shot before
    autostop): the same rings, draws, refractions and stops give the same count."""
    from tracer import photons
    from tracer.prepared_scene import PreparedScene
    ps = PreparedScene(_load(tmp_path, GLASS))
    photons.prepare(ps)
    assert len(ps.photon_map) == 15575
    # every photon lies on the floor or on the sphere (stored where it left the glass)
    p = ps.photon_map.point
    on_sphere = np.abs(np.linalg.norm(p - [0, 1, 0], axis=1) - 1) < 1e-6
    assert np.all(on_sphere | (np.abs(p[:, 1]) < 1e-6)) and on_sphere.any()


def test_a_glass_caustic_matches_povray(render_both, tmp_path):
    """One light, one target: POV-Ray is deterministic (see above).  With POV-Ray's own estimate
    of the gather radius (photons sampled at rand() indices into its kd-tree, laid out as POV-Ray
    lays it out from the photons in its storing order, and gathered as POV-Ray's search gathers:
    tracer/photons/kd_order.py, kd_search.py) 99.97% of pixels are within 2/255 at 160x120 (99.92%
    with an exact search over photons in shooting order, 99.55% in the batches' order)."""
    path = tmp_path / "glass.pov"
    path.write_text(GLASS)
    reference, ours = render_both(path, 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    # the caustic is there: the floor under the sphere is brighter than without photons
    assert reference[80:100, 60:100].mean() > 40


DISPERSIVE = GLASS.replace("spacing 0.02", "spacing 0.035").replace(
    "interior { ior 1.5 }", "interior { ior 1.5 dispersion 1.15 dispersion_samples 4 }")


def test_photons_through_a_dispersive_interior_are_split_into_bands(tmp_path):
    """POV-Ray 3.7.0 stores 20106 photons for DISPERSIVE (a white photon split into 4 bands where
    it enters the glass, each band on alone): povc the same; the bands' tints sum to about white."""
    from tracer import photons
    from tracer.dispersion import band_hue
    from tracer.prepared_scene import PreparedScene
    ps = PreparedScene(_load(tmp_path, DISPERSIVE))
    photons.prepare(ps)
    assert len(ps.photon_map) == 20106
    assert np.allclose(sum(band_hue(b, 4) for b in range(4)) / 4, 1.0, atol=0.1)


def test_a_dispersive_caustic_matches_povray(render_both, tmp_path):
    """DISPERSIVE at 160x120: 99.90% of pixels within 2/255 (POV-Ray +WT1, +WT2 and +WT4 agree to
    the pixel; POV-Ray's image of the glass without dispersion is 87.4% within 2/255 of it)."""
    path = tmp_path / "dispersive.pov"
    path.write_text(DISPERSIVE)
    reference, ours = render_both(path, 160, 120)
    assert difference_metrics(reference, ours)["pct_within_2_255"] >= 99.5


def test_the_photon_scene_matches_povray_at_320x240(render_both):
    reference, ours = render_both(SCENES / "75_photons.pov", 320, 240)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


def test_quality_8_shoots_no_photons(tmp_path):
    """POV-Ray's +Q8 drops photons with radiosity (its Q_ADVANCED_LIGHT flag)."""
    from compare.quality import at_quality
    scene = _load(tmp_path, GLASS)
    assert at_quality(scene, 9).settings.photons is not None
    assert at_quality(scene, 8).settings.photons is None


def test_a_photon_map_saved_by_povray_is_loaded(povray, render_both, tmp_path):
    """photons { load_file }: POV-Ray saves GLASS's photon map (save_file), then renders the scene
    from it (load_file) as povc does from the same file, to the pixel where the estimate of the
    gather radius picks photons by their place in POV-Ray's kd-tree (the file's order)."""
    import subprocess

    saving = tmp_path / "save.pov"
    saving.write_text(GLASS.replace("spacing 0.02", 'spacing 0.02 save_file "glass.ph"'))
    subprocess.run([povray.exe, "-D", "+W32", "+H24", "-GA", f"+O{tmp_path / 'save.png'}", str(saving)],
                   cwd=tmp_path, capture_output=True, timeout=120, check=True)
    assert (tmp_path / "glass.ph").stat().st_size > 20 * 1000
    loading = tmp_path / "load.pov"
    loading.write_text(GLASS.replace("spacing 0.02", 'spacing 0.02 load_file "glass.ph"'))
    scene = load_scene(loading)
    assert scene.settings.photons.load_file == str(tmp_path / "glass.ph")
    reference, ours = render_both(loading, 160, 120)
    assert difference_metrics(reference, ours)["pct_within_2_255"] >= 99.9


def test_a_photon_map_file_must_be_povrays_format(tmp_path):
    (tmp_path / "bad.ph").write_bytes(b"\x10\x00\x00\x00" + b"\x00" * 30)
    with pytest.raises(SceneError, match=r"scene.pov:2:.*Could not load photon map \(bad.ph\).*ends inside"):
        _load(tmp_path, '#version 3.7;\nglobal_settings { photons { spacing 0.1 load_file "bad.ph" } }')
    with pytest.raises(SceneError, match="cannot find photon map file 'missing.ph'"):
        _load(tmp_path, 'global_settings { photons { spacing 0.1 load_file "missing.ph" } }')


def test_a_photon_map_saved_by_povc_is_loaded_by_povray(povray, tmp_path):
    """photons { save_file }: povc writes its photons in POV-Ray's format and kd-tree order; POV-Ray
    loading that file draws what povc drew (99.90% of pixels within 2/255)."""
    import subprocess

    import OpenImageIO as oiio

    from compare.options import RenderOptions
    from compare.povc import render_uint8

    saving = tmp_path / "save.pov"
    saving.write_text(GLASS.replace("spacing 0.02", 'spacing 0.02 save_file "povc.ph"'))
    ours = render_uint8(saving, RenderOptions(width=160, height=120))[0]
    assert (tmp_path / "povc.ph").stat().st_size == 4 + 20 * 15575 + 4
    loading = tmp_path / "load.pov"
    loading.write_text(GLASS.replace("spacing 0.02", 'spacing 0.02 load_file "povc.ph"'))
    subprocess.run([povray.exe, "-D", "+W160", "+H120", "-GA", f"+O{tmp_path / 'load.png'}", str(loading)],
                   cwd=tmp_path, capture_output=True, timeout=120, check=True)
    image = oiio.ImageInput.open(str(tmp_path / "load.png"))
    theirs = image.read_image(format="uint8")[..., :3]
    image.close()
    assert difference_metrics(theirs, ours)["pct_within_2_255"] >= 99.5


def test_the_kd_tree_is_povrays_balanced_layout():
    """Each range's middle photon records the axis its range spreads widest along, and the range
    is split there (POV-Ray's half quicksort: its last two-photon step may leave those two in the
    wrong order, as POV-Ray's own files show, so the split is checked away from the ends)."""
    from tracer.photons.kd_order import kd_order

    point = np.random.default_rng(3).normal(size=(777, 3)) * [1.0, 3.0, 0.5]
    order, info = kd_order(point)
    assert sorted(order) == list(range(777))
    p = point[order].astype(np.float32)
    ranges = [(0, 776)]
    while ranges:
        start, end = ranges.pop()
        if end <= start:
            if end == start:
                assert info[start] == 0
            continue
        mid = (start + end) >> 1
        spread = p[start:end + 1].max(axis=0) - p[start:end + 1].min(axis=0)
        assert info[mid] == np.argmax(spread)
        if end - start > 8:
            values = np.sort(p[start:end + 1, info[mid]])
            assert values[mid - start - 2] <= p[mid, info[mid]] <= values[mid - start + 2]
        ranges += [(start, mid - 1), (mid + 1, end)]


def test_a_photon_map_is_written_only_where_the_scene_may_write(tmp_path):
    with pytest.raises(SceneError, match="not permitted to write to"):
        _load(tmp_path, 'global_settings { photons { spacing 0.1 save_file "/proc/povc.ph" } }')
