"""The POV-Ray reference runner: rendering, its cache, its neutral configuration."""
import numpy as np
import pytest

from compare.options import RenderOptions
from compare.povray import (PovrayError, default_cache_dir, error_text, render_reference,
                            trace_seconds, warnings)

SCENE = """#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "tint.inc"
camera { location <0, 0, -4> look_at <0, 0, 0> }
light_source { <3, 5, -6> color rgb 1 }
sphere { <0, 0, 0>, 1 pigment { color Tint } }
"""
SMALL = RenderOptions(width=32, height=24)


@pytest.fixture
def scene(tmp_path):
    """A tiny scene in its own folder, including a file from a library folder."""
    folder, lib = tmp_path / "scene", tmp_path / "lib"
    folder.mkdir(), lib.mkdir()
    (folder / "tiny.pov").write_text(SCENE)
    (lib / "tint.inc").write_text("#declare Tint = rgb <1, 0, 0>;\n")
    return folder / "tiny.pov", lib


def render(scene_and_lib, cache, **kw):
    path, lib = scene_and_lib
    opts = RenderOptions(width=32, height=24, library_paths=(str(lib),))
    return render_reference(path, opts, cache_dir=cache, **kw)


def test_renders_and_caches(povray, scene, tmp_path):
    cache = tmp_path / "cache"
    first = render(scene, cache)
    assert not first.cache_hit
    assert first.image.shape == (24, 32, 3) and first.image.dtype == np.uint8
    assert first.version == povray.version
    assert first.trace_seconds is not None and first.wall_seconds > 0
    assert first.warnings == []
    assert first.image_path.parent == cache and first.image_path.is_file()
    centre = first.image[12, 16].astype(int)
    assert centre[0] > 100 and centre[1] < 30 and centre[2] < 30  # a red sphere
    second = render(scene, cache)
    assert second.cache_hit
    assert np.array_equal(second.image, first.image)
    assert second.trace_seconds == first.trace_seconds


def test_changing_an_included_file_invalidates_the_cache(povray, scene, tmp_path):
    cache = tmp_path / "cache"
    red = render(scene, cache)
    (scene[1] / "tint.inc").write_text("#declare Tint = rgb <0, 0, 1>;\n")
    blue = render(scene, cache)
    assert not blue.cache_hit
    assert blue.image_path != red.image_path
    assert blue.image[12, 16, 2] > 100 and blue.image[12, 16, 0] < 30


def test_options_are_part_of_the_key(povray, scene, tmp_path):
    cache = tmp_path / "cache"
    render(scene, cache)
    path, lib = scene
    other = render_reference(path, RenderOptions(16, 12, library_paths=(str(lib),)),
                             cache_dir=cache)
    assert not other.cache_hit and other.image.shape == (12, 16, 3)


def test_use_cache_false_reruns(povray, scene, tmp_path):
    cache = tmp_path / "cache"
    render(scene, cache)
    assert not render(scene, cache, use_cache=False).cache_hit


def test_user_configuration_is_ignored(povray, scene, tmp_path, monkeypatch):
    path, lib = scene
    # POV-Ray would read these; the runner must not let them change the render.
    (path.parent / "povray.ini").write_text("Width=7\nHeight=5\nAntialias=On\n")
    monkeypatch.setenv("POVINI", str(path.parent / "povray.ini"))
    result = render(scene, tmp_path / "cache")
    assert result.image.shape == (24, 32, 3)


def test_relative_includes_resolve_in_the_scene_folder(povray, tmp_path, monkeypatch):
    (tmp_path / "tint.inc").write_text("#declare Tint = rgb <0, 1, 0>;\n")
    (tmp_path / "s.pov").write_text(SCENE)
    monkeypatch.chdir("/")
    result = render_reference(tmp_path / "s.pov", SMALL, cache_dir=tmp_path / "cache")
    assert result.image[12, 16, 1] > 100


def test_warnings_are_collected(povray, tmp_path):
    (tmp_path / "w.pov").write_text(  # no assumed_gamma: POV-Ray 3.7 warns
        "#version 3.7;\ncamera { location -4*z look_at 0 }\nsphere { 0, 1 pigment { rgb 1 } }\n")
    result = render_reference(tmp_path / "w.pov", SMALL, cache_dir=tmp_path / "cache")
    # POV-Ray wraps its console at 80 columns, sometimes inside a word: compare without spaces
    assert any("assumed_gamma" in w.replace(" ", "") for w in result.warnings), result.warnings
    again = render_reference(tmp_path / "w.pov", SMALL, cache_dir=tmp_path / "cache")
    assert again.cache_hit and again.warnings == result.warnings


def test_povray_errors_carry_its_message(povray, tmp_path):
    (tmp_path / "bad.pov").write_text("#version 3.7;\nsphere { 0, 1 pigment { color Nope } }\n")
    with pytest.raises(PovrayError) as e:
        render_reference(tmp_path / "bad.pov", SMALL, cache_dir=tmp_path / "cache")
    assert "Nope" in str(e.value) and "line 2" in str(e.value)
    assert not list((tmp_path / "cache").glob("*.png"))


def test_missing_scene(povray, tmp_path):
    with pytest.raises(FileNotFoundError):
        render_reference(tmp_path / "absent.pov", SMALL, cache_dir=tmp_path / "cache")


def test_cache_folder_from_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("POVC_CACHE", str(tmp_path / "c"))
    assert default_cache_dir() == tmp_path / "c"
    monkeypatch.delenv("POVC_CACHE")
    assert default_cache_dir().parts[-2:] == (".cache", "povray")


LOG = """Warning Stream to console.......On
==== [Parsing...] ==========================================================
File 'a.pov' line 3: Parse Warning: Something odd
 continues here.
Possible Parse Error: assumed_gamma not specified
 in this scene.
----------------------------------------------------------------------------
Render Time:
  Photon Time:      No photons
  Trace Time:       0 hours  0 minutes  1 seconds (1.250 seconds)
              using 2 thread(s) with 2.400 CPU-seconds total
"""


def test_log_parsing():
    assert warnings(LOG) == ["File 'a.pov' line 3: Parse Warning: Something odd continues here.",
                             "Possible Parse Error: assumed_gamma not specified in this scene."]
    assert trace_seconds(LOG) == 1.25
    assert trace_seconds("nothing") is None


def test_error_text():
    log = ("==== [Parsing...] ====\nFile 'b.pov' line 2: Parse Error: Expected 'x',\n"
           " found 'y'.\nFatal error in parser: Cannot parse input.\nRender failed\n")
    text = error_text(log)
    assert "Parse Error: Expected 'x', found 'y'." in text and "Render failed" in text
    assert error_text("one\ntwo\n") == "one\ntwo"


def test_wrapped_messages_are_rejoined():
    # A full 80-column line broken mid-word, then a break at a space.
    long_path = "/tmp/" + "x" * 72
    log = ("==== [Parsing...] ====\n" + f"File '{long_path}"[:80] + "\n"
           + f"File '{long_path}"[80:] + "/a.pov' line 2: Parse Error: Expected\n"
           + " something.\nRender failed\n")
    text = error_text(log)
    assert f"File '{long_path}/a.pov' line 2: Parse Error: Expected something." in text


def test_isosurface_gradient_warnings_are_collected():
    log = ("==== [Parsing...] ====\n"
           "Shutdown Warning: the isosurface's max_gradient (1.1) was lower than the\n"
           " gradient found (8.2); it may have holes.\nPOV-Ray finished\n")
    assert warnings(log) == ["Shutdown Warning: the isosurface's max_gradient (1.1) was lower "
                             "than the gradient found (8.2); it may have holes."]


def test_messages_printed_before_the_banner_are_kept():
    # POV-Ray's threads race: a parse error or warning may come out just before "[Parsing...]"
    log = ("  Warning Stream to console.......On\n"
           "File 'b.pov' line 2: Parse Error: No matching } in 'pigment', undeclared\n"
           " identifier 'Nope' found instead\n"
           "==== [Parsing...] ====\nFatal error in parser: Cannot parse input.\n")
    assert "undeclared identifier 'Nope' found instead" in error_text(log)
    log = ("  Warning Stream to console.......On\nPossible Parse Error: assumed_gamma not specified\n"
           " in this scene.\n==== [Parsing...] ====\n")
    assert warnings(log) == ["Possible Parse Error: assumed_gamma not specified in this scene."]
