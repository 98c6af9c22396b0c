"""+UA / Output_Alpha (tracer/alpha.py, compare/outputs.py): povc's RGBA files against POV-Ray's,
all four channels, in every format POV-Ray writes alpha in."""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tracer.alpha import unpremultiplied

ROOT = Path(__file__).resolve().parent.parent
SCENE = ROOT / "scenes" / "96_alpha.pov"
MATCH_PCT = 99.5


def _read(path: Path):
    """(channels, format name, pixels as stored: straight alpha is not multiplied in)."""
    import OpenImageIO as oiio

    config = oiio.ImageSpec()
    config.attribute("oiio:UnassociatedAlpha", 1)
    inp = oiio.ImageInput.open(str(path), config)
    assert inp is not None, oiio.geterror()
    spec = inp.spec()
    pixels = np.asarray(inp.read_image(0, 0, 0, spec.nchannels, spec.format))
    inp.close()
    return spec.nchannels, str(spec.format), pixels


def _render_both(povray, tmp_path, scene_text, args, name):
    """POV-Ray's and povc's files for the same switches (+O``name``)."""
    files = []
    for side in ("povray", "povc"):
        folder = tmp_path / side
        folder.mkdir(exist_ok=True)
        (folder / "scene.pov").write_text(scene_text)
        home = tmp_path / "home"
        (home / ".povray" / "3.7").mkdir(parents=True, exist_ok=True)
        (home / ".povray" / "3.7" / "povray.conf").write_text("[File I/O Security]\nnone\n")
        if side == "povray":
            command = [povray.exe, "scene.pov", "-D", "-GA", f"+O{name}", *args]
            env = {k: v for k, v in os.environ.items() if not k.startswith("POV")}
            env["HOME"] = str(home)
        else:
            command = [sys.executable, "-m", "compare.cli", "scene.pov", f"+O{name}", *args]
            env = dict(os.environ, PYTHONPATH=os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")])))
        proc = subprocess.run(command, cwd=folder, capture_output=True, text=True, env=env, timeout=300)
        assert proc.returncode == 0, proc.stdout + proc.stderr
        files.append(folder / name)
    return files


def _within(a, b, top):
    """The % of pixels whose every channel is within 2/255 (of the format's full scale)."""
    tolerance = 2.0 * top / 255
    return 100.0 * (np.abs(a.astype(float) - b.astype(float)) <= tolerance).all(axis=2).mean()


@pytest.mark.parametrize("args, name, channels, fmt, top", [
    (["+FN"], "a.png", 4, "uint8", 255),
    (["+FN16"], "a.png", 4, "uint16", 65535),
    (["+FT"], "a.tga", 4, "uint8", 255),
    (["+FC"], "a.tga", 4, "uint8", 255),
    (["+FB"], "a.bmp", 4, "uint8", 255),
])
def test_alpha_file_matches_povray(povray, tmp_path, args, name, channels, fmt, top):
    ref_path, ours_path = _render_both(povray, tmp_path, SCENE.read_text(), ["+W160", "+H120", "+UA", *args], name)
    ref, ours = _read(ref_path), _read(ours_path)
    assert ref[:2] == ours[:2] == (channels, fmt)
    alpha = ref[2][..., 3]
    assert len(np.unique(alpha)) > 10 and (alpha < top).mean() > 0.5      # the test means something
    assert _within(ref[2], ours[2], top) >= MATCH_PCT


def test_alpha_antialiased_matches_povray(povray, tmp_path):
    """Antialiasing averages colour and transmittance alike."""
    ref, ours = (_read(p)[2] for p in _render_both(povray, tmp_path, SCENE.read_text(),
                                                   ["+W160", "+H120", "+UA", "+A0.3"], "a.png"))
    assert _within(ref, ours, 255) >= MATCH_PCT


def test_exr_alpha_is_premultiplied_as_povrays(povray, tmp_path):
    """OpenEXR keeps the colours premultiplied (half floats); without over-bright transparent
    pixels (whose alpha povc writes raised, see tracer/alpha.py) the alpha is the traced one."""
    text = SCENE.read_text().replace("finish { phong 1 phong_size 20 }", "").replace("finish { specular 0.8 }", "")
    ref, ours = (_read(p) for p in _render_both(povray, tmp_path, text, ["+W160", "+H120", "+UA", "+FE"], "a.exr"))
    assert ref[:2] == ours[:2] == (4, "half")
    assert np.abs(ref[2].astype(float) - ours[2].astype(float)).max() < 2.0 / 255


def test_without_ua_there_is_no_alpha(povray, tmp_path):
    """-UA (the default) writes RGB, the background composed over black, as POV-Ray does."""
    ref, ours = (_read(p) for p in _render_both(povray, tmp_path, SCENE.read_text(), ["+W80", "+H60", "-UA"], "a.png"))
    assert ref[0] == ours[0] == 3
    assert _within(ref[2], ours[2], 255) >= MATCH_PCT


def test_ini_output_alpha(povray, tmp_path):
    """Output_Alpha=on is +UA."""
    ref, ours = (_read(p) for p in _render_both(povray, tmp_path, SCENE.read_text(),
                                                ["+W80", "+H60", "Output_Alpha=on"], "a.png"))
    assert ref[0] == ours[0] == 4 and _within(ref[2], ours[2], 255) >= MATCH_PCT


def test_unpremultiplied_raises_alpha_of_bright_pixels():
    """POV-Ray's rule (base/image/encoding.cpp): alpha raised to the pixel's grey brightness, at most 1."""
    rgba = np.array([[0.3, 0.2, 0.1, 0.5], [0.9, 0.6, 0.3, 0.5], [0.0, 0.0, 0.0, 0.0], [3.0, 3.0, 3.0, 0.2]])
    out = unpremultiplied(rgba)
    assert np.allclose(out[0], [0.6, 0.4, 0.2, 0.5])
    bright = 0.297 * 0.9 + 0.589 * 0.6 + 0.114 * 0.3
    assert np.isclose(out[1, 3], bright) and np.allclose(out[1, :3] * bright, rgba[1, :3])
    assert np.allclose(out[2], 0) and np.allclose(out[3], [3, 3, 3, 1])


MEDIA = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at <0, 0.3, 0> }
light_source { <3, 5, -4> color rgb 1 }
box { <-1.5, -0.5, -0.5>, <0, 1, 0.5> pigment { rgbt 1 } hollow
      interior { media { absorption <0.5, 0.8, 1.2> emission 0.1 } } }
sphere { <0.8, 0.3, 0.5>, 0.5 pigment { rgb <1, 0.5, 0.2> } }
"""


def test_media_dim_the_alpha_as_povrays(povray, tmp_path):
    """Media take their grey share of the transmittance (POV-Ray's media.cpp): alpha grows with
    the absorbing box's depth."""
    ref, ours = (_read(p)[2] for p in _render_both(povray, tmp_path, MEDIA, ["+W80", "+H60", "+UA"], "m.png"))
    assert len(np.unique(ref[..., 3])) > 20
    assert _within(ref, ours, 255) >= MATCH_PCT


def test_bands_keep_the_alpha(tmp_path):
    """A still rendered in bands (a cluster's way) has the one-process render's alpha."""
    import sdl
    import tracer
    from tracer.bands import BAND_ROWS, assemble, render_band

    scene = sdl.parse_text(SCENE.read_text(), width=32, height=2 * BAND_ROWS)
    scene.settings.output_alpha = True
    whole, _ = tracer.render(scene, 32, 2 * BAND_ROWS, workers=1)
    assert whole.shape == (2 * BAND_ROWS, 32, 4) and 0 < whole[..., 3].min() < 1
    bands = [render_band(scene, 32, 2 * BAND_ROWS, k * BAND_ROWS, (k + 1) * BAND_ROWS)[0] for k in (0, 1)]
    assert np.allclose(assemble(scene, bands), whole)


@pytest.mark.parametrize("args, name", [(["+FP"], "a.ppm"), (["+FJ"], "a.jpg")])
def test_formats_without_alpha_get_the_colours_over_black(povray, tmp_path, args, name):
    """PPM and JPEG have no alpha: with +UA POV-Ray writes its premultiplied colours there."""
    ref, ours = (_read(p) for p in _render_both(povray, tmp_path, SCENE.read_text(),
                                                ["+W80", "+H60", "+UA", *args], name))
    assert ref[0] == ours[0] == 3
    assert _within(ref[2], ours[2], 255) >= MATCH_PCT
