"""What POV-Ray accepts in an assigned value and in min_extent()/max_extent(): colour keywords only
where a colour starts (POV-Ray 3.5 and later), every term of the expression after ``rgb`` (a colour's
filter and transmit too), a colour's modifiers taking a whole expression (``rgb 1 filter 0.2 + 0.3``),
before 3.5 a value that starts with a declared colour read as a colour (``Red*0.5 filter 1``),
``srgb`` after assumed_gamma only, a declared object (never one written inline), an image map
pigment's size; compared with POV-Ray 3.7's #debug output and parse errors."""
import subprocess

import numpy as np
import OpenImageIO as oiio
import pytest

from debug_output import povc_lines, povray_lines, write_scene
from sdl import SceneError, parse_text

ACCEPTED = r'''#version 3.7;
#include "colors.inc"
#macro P(S) #debug concat("|", S, "\n") #end
#macro C5(V) P(vstr(5, V, ",", 0, 3)) #end
#declare A = color Red transmit 0.5; C5(A)
#declare B = rgb 1 filter 0.25; C5(B)
#declare C = color Red + Blue transmit 0.5; C5(C)
#declare D = transmit 0.5 red 1; C5(D)
#declare E = Red.red + Blue.blue; P(str(E, 0, 3))
C5(color Green filter 0.5)
#declare T = rgbt <1, 1, 1, 0.5>;
C5(rgb 0.2 + Red)
C5(rgb T)
C5(rgbt T)
C5(color rgb T * 0.5)
C5(rgb <1, 2, 3, 4>)
C5(color Red*0.5 filter 1)
C5(rgb 1 filter 0.2 + 0.3)
C5(rgb <1, 0, 0> filter 0.25*2 transmit 0.1 + 0.1)
#declare S = sphere { <1, 2, 3>, 1 }
#declare O = array[2] { S, box { -1, 2 } }
#macro Extent(Obj) max_extent(Obj) #end
P(vstr(3, max_extent(O[1]), ",", 0, 3))
P(vstr(3, Extent(S), ",", 0, 3))
P(vstr(3, min_extent(S), ",", 0, 3))
P(vstr(3, max_extent(), ",", 0, 3))
#declare Img = pigment { image_map { png "img.png" } }
P(vstr(3, max_extent(Img), ",", 0, 3))
#version 3.1;
#declare F = Red + Blue transmit 0.5;
#declare G = Red*0.5 filter 1;
#version 3.7;
C5(F)
C5(G)
'''


def _image(folder):
    out = oiio.ImageOutput.create(str(folder / "img.png"))
    out.open(str(folder / "img.png"), oiio.ImageSpec(5, 3, 3, oiio.UINT8))
    out.write_image(np.zeros((3, 5, 3), np.uint8))
    out.close()


def test_accepted_values_and_extents_match_povray_line_by_line(povray, tmp_path):
    _image(tmp_path)
    scene = write_scene(tmp_path, "accepted.pov", ACCEPTED)
    extra = [f"+L{povray.include_dir}"] if povray.include_dir else []
    expected = povray_lines(povray, scene, *extra)
    assert len(expected) == 21
    assert povc_lines(scene) == expected


SRGB = r'''#version 3.7;
global_settings { assumed_gamma 2.2 }
#declare A = srgb <0.5, 0.02, 1>;
#declare B = srgbft <0.3, 0.7, 0.9, 0.5, 0.25>;
#declare C = srgbt <-0.2, 0.04045, 0.04>;
#debug concat("|", vstr(5, A, ",", 0, 6), "\n")
#debug concat("|", vstr(5, B, ",", 0, 6), "\n")
#debug concat("|", vstr(5, C, ",", 0, 6), "\n")
'''


def test_srgb_decodes_into_the_working_gamma_as_povray(povray, tmp_path):
    """In single precision, as POV-Ray: 0.02 gives 0.052799 where double precision gives 0.052798."""
    scene = write_scene(tmp_path, "srgb.pov", SRGB)
    expected = povray_lines(povray, scene)
    assert len(expected) == 3
    assert povc_lines(scene) == expected


REFUSED = [
    ("#declare C = srgb 0.5;", 19, "Cannot parse sRGB colors before assumed_gamma has been set."),
    ("#declare C = Red transmit 0.5;", 18, "color keyword 'transmit' found in an expression"),
    ("#local C = 0.5 * Red filter 1;", 22, "color keyword 'filter' found in an expression"),
    ("#declare C = (Red transmit 0.5);", 19, "color keyword 'transmit' found in an expression"),
    ("#declare C = Red + rgb 1;", 20, "color keyword 'rgb' found in an expression"),
    ("#macro M(A) #end M(Red transmit 0.5)", 24, "color keyword 'transmit' found in an expression"),
    ("#version 3.1; #declare C = Red + rgb 1;", 34, "color keyword 'rgb' found in a colour's expression"),
    ("#version 3.1; #declare C = Red + filter 1;", 34, "color keyword 'filter' found in a colour's expression"),
    ("#declare E = max_extent(sphere { 0, 1 });", 25, "Expected ')', sphere found instead"),
    ("#declare E = min_extent(box { 0, 1 });", 25, "Expected ')', box found instead"),
    ("#declare P = pigment { Red } #declare E = max_extent(P);", 54,
     "The parameter to max_extent must be an image map pigment identifier"),
]


@pytest.mark.parametrize("line, column, message", REFUSED, ids=[r[0] for r in REFUSED])
def test_what_povray_refuses_is_refused_at_its_place(povray, tmp_path, line, column, message):
    scene = write_scene(tmp_path, "refused.pov", '#version 3.7;\n#include "colors.inc"\n' + line)
    extra = [f"+L{povray.include_dir}"] if povray.include_dir else []
    proc = subprocess.run([povray.exe, "-D", "+W8", "+H8", "-GR", "-GS", "-GW", "+FN", f"+O{tmp_path / 'x.png'}",
                           *extra, scene.name], cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert "line 3: Parse Error" in proc.stdout + proc.stderr
    with pytest.raises(SceneError) as e:
        parse_text('#version 3.7;\n#include "colors.inc"\n' + line, "t.pov")
    assert (e.value.line, e.value.column) == (3, column) and e.value.message.startswith(message), e.value
