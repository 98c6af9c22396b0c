"""File names without an extension: POV-Ray's order of the names it tries, the image type it takes,
and every image-reading block finding its file so (against POV-Ray at 80x60)."""
import subprocess

import numpy as np
import OpenImageIO as oiio
import pytest

from compare.metrics import difference_metrics
from compare.options import RenderOptions
from compare.povc import render_uint8
from sdl import load_scene
from sdl.errors import SceneError
from sdl.file_names import FONT_EXTENSIONS, IMAGE_EXTENSIONS, extension, image_type, names_tried


def test_a_name_without_its_types_extension_tries_the_extensions_first_then_itself():
    assert names_tried("maps/wood", IMAGE_EXTENSIONS["png"]) == ["maps/wood.png", "maps/wood.PNG", "maps/wood"]
    assert names_tried("wood", IMAGE_EXTENSIONS["jpeg"]) == ["wood.jpg", "wood.JPG", "wood.jpeg", "wood.JPEG", "wood"]
    # another type's extension is no extension of this type: appended to
    assert names_tried("wood.png", IMAGE_EXTENSIONS["tga"]) == ["wood.png.tga", "wood.png.TGA", "wood.png"]


def test_a_name_written_with_one_of_its_types_extensions_is_tried_first():
    assert names_tried("wood.PNG", IMAGE_EXTENSIONS["png"])[0] == "wood.PNG"
    assert names_tried("crystal.ttf", FONT_EXTENSIONS) == ["crystal.ttf", "crystal.ttf.ttf", "crystal.ttf.TTF"]
    # the comparison is exact: .Png is not one of them
    assert names_tried("wood.Png", IMAGE_EXTENSIONS["png"])[-1] == "wood.Png"


def test_the_image_type_is_the_keyword_else_the_extension_else_png():
    assert image_type("a.tga", "png") == "png"
    assert image_type("a.JPEG") == "jpeg" and image_type("dir.d/a.Tif") == "tiff"
    assert image_type("dir.d/a") == "png"           # a dot in the folder is no extension
    assert extension("dir.d/a") == "" and extension("a.b.gif") == ".gif"
    with pytest.raises(ValueError, match="Could not determine valid image file type from extension"):
        image_type("a.pov")


def _write(path, pixels):
    out = oiio.ImageOutput.create(str(path))
    out.open(str(path), oiio.ImageSpec(pixels.shape[1], pixels.shape[0], pixels.shape[2], oiio.UINT8))
    out.write_image(pixels)
    out.close()


def _images(folder):
    tex = np.zeros((8, 8, 3), np.uint8)
    tex[:4] = 255
    tex[:, :4, 1] = 200
    _write(folder / "tex.png", tex)
    _write(folder / "UP.PNG", tex[::-1].copy())             # found as UP.PNG after UP.png is not
    _write(folder / "hf.tga", (np.indices((6, 6)).sum(0) * 20).astype(np.uint8)[:, :, None].copy())


SCENE = """#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -4> look_at <0, 0, 0> angle 50 }
light_source { <2, 6, -4> rgb 1 }
height_field { tga "hf" smooth translate <-0.5, 0, -0.5> scale <2, 0.5, 2> translate <-1.2, 0, 0>
  pigment { image_map { "UP" } rotate x*90 } }
box { <0, 0, -1>, <1.5, 1, 1>
  pigment { image_pattern { "tex" } color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } }
  normal { bump_map { png "tex" bump_size 3 } scale 0.3 } }
plane { y, -0.01 texture { material_map { "tex" texture { pigment { rgb 0.3 } }
  texture { pigment { rgb <0, 1, 0> } } } rotate x*90 } }
"""


def test_every_image_block_finds_a_file_named_without_extension_as_povray(render_both, tmp_path):
    _images(tmp_path)
    scene = tmp_path / "no_extensions.pov"
    scene.write_text(SCENE)
    reference, ours = render_both(scene, 80, 60)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10


@pytest.mark.parametrize("item, message", [
    ('"nothere"', "cannot find image 'nothere', even after trying to append .png, .PNG"),
    ('jpeg "nothere"', "cannot find image 'nothere', even after trying to append .jpg, .JPG, .jpeg, .JPEG"),
    ('"tex.xyz"', "Could not determine valid image file type from extension."),
])
def test_what_is_not_found_says_so_at_its_place(tmp_path, item, message):
    _images(tmp_path)
    scene = tmp_path / "bad.pov"
    scene.write_text(f"plane {{ y, 0 pigment {{ image_map {{ {item} }} }} }}\n")
    with pytest.raises(SceneError) as e:
        load_scene(scene, width=8, height=6)
    assert e.value.message == message and e.value.line == 1 and e.value.column == 36 + item.index("\"")


def test_a_density_file_and_a_font_are_found_without_their_extensions(tmp_path):
    """POV-Ray appends .df3 to a density file's name and .ttf to a font's."""
    (tmp_path / "cloud.df3").write_bytes(np.array([2, 1, 1], ">u2").tobytes() + bytes([0, 255]))
    scene = tmp_path / "dens.pov"
    scene.write_text('box { 0, 1 pigment { density_file df3 "cloud" color_map { [0 rgb 0] [1 rgb 1] } } }\n'
                     'text { ttf "timrom" "A" 1, 0 }\n')
    try:
        loaded = load_scene(scene, width=8, height=6)
    except SceneError as e:
        if "font" in e.message:
            pytest.skip("POV-Ray's fonts are not installed")
        raise
    np.testing.assert_array_equal(loaded.objects[0].texture.pigment.density, [[[0.0, 1.0]]])


def test_a_name_without_extension_or_keyword_takes_the_output_file_types_image_type():
    assert image_type("a", None, "T") == "tga" and image_type("a", None, "C") == "tga"
    assert image_type("a", None, "J") == "jpeg" and image_type("a", None, "N") == "png"
    assert image_type("a.png", None, "T") == "png" and image_type("a", "gif", "T") == "gif"


FILE_TYPE_SCENE = """#version 3.7;
global_settings { assumed_gamma 1 }
camera { orthographic location <0.5, 0.5, -1> look_at <0.5, 0.5, 0> right x up y }
plane { z, 0 pigment { image_map { "which" } } finish { ambient 1 diffuse 0 } }
"""


@pytest.mark.parametrize("letter", ["T", "N"])
def test_the_image_read_for_a_bare_name_follows_plus_f_as_in_povray(povray, tmp_path, letter):
    """which.tga is red, which.png green: POV-Ray's +FT reads the Targa, +FN (its default) the PNG."""
    _write(tmp_path / "which.tga", np.tile(np.array([255, 0, 0], np.uint8), (2, 2, 1)))
    _write(tmp_path / "which.png", np.tile(np.array([0, 255, 0], np.uint8), (2, 2, 1)))
    scene = tmp_path / "file_type.pov"
    scene.write_text(FILE_TYPE_SCENE)
    out = tmp_path / f"povray.{'tga' if letter == 'T' else 'png'}"
    subprocess.run([povray.exe, f"+I{scene.name}", f"+O{out}", f"+F{letter}", "+W8", "+H8", "-D", "-P",
                    "-GR", "-GS", "-GW"], cwd=tmp_path, capture_output=True, timeout=60, check=True)
    reference = oiio.ImageInput.open(str(out)).read_image(format=oiio.UINT8)
    ours, _ = render_uint8(scene, RenderOptions(width=8, height=8, output_type=letter))
    expected = [255, 0, 0] if letter == "T" else [0, 255, 0]
    assert reference[4, 4, :3].tolist() == expected
    assert ours[4, 4].tolist() == expected
