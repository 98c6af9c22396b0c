"""Array initialisers and element assignments read as POV-Ray 3.7 reads them: each element is an
assigned value (colour keywords only where a colour starts), and an array keeps the numeric type of
its first element (float, uv vector, vector, 4d-vector, colour); compared with POV-Ray's #debug
output and parse errors."""
import subprocess

import pytest

from debug_output import povc_lines, povray_lines, write_scene
from sdl import SceneError, parse_text

ACCEPTED = r'''#version 3.7;
#include "colors.inc"
#macro P(S) #debug concat("|", S, "\n") #end
#macro C5(V) P(vstr(5, V, ",", 0, 3)) #end
#declare A = array[3] { rgb <1, 0, 0> filter 0.5, Red, color Blue transmit 0.25 }
C5(A[0]) C5(A[1]) C5(A[2])
#declare B = array[2] { <1, 2, 3, 4, 5>, rgb 1 }
C5(B[0]) C5(B[1])
#declare U = array[2] { <1, 2>, <3, 4> * (1 < 2) }
C5(U[1])
C5(rgb <0.25, 0.5, 0.75> filter 0.5)
#declare D = array[2];
#declare D[0] = <1, 2, 3, 4>;
#declare D[1] = <5, 6, 7, 8>;
C5(D[1])
'''


def test_accepted_initialisers_match_povray_line_by_line(povray, tmp_path):
    scene = write_scene(tmp_path, "accepted.pov", ACCEPTED)
    extra = [f"+L{povray.include_dir}"] if povray.include_dir else []
    expected = povray_lines(povray, scene, *extra)
    assert len(expected) == 8
    assert povc_lines(scene) == expected


REFUSED = [
    ("#declare A = array[2] { Red filter 0.5, Blue }", 29, "color keyword 'filter' found in an expression"),
    ("#declare A = array[2] { Blue, 0.5 * Red transmit 1 }", 41, "color keyword 'transmit' found"),
    ("#declare A = array[2] { Red + rgb 1, Blue }", 31, "color keyword 'rgb' found in an expression"),
    ("#declare A = array[2] { rgb 1, <1, 0, 0> }", 32, "this array holds colours: cannot assign a vector"),
    ("#declare A = array[2] { <1, 0, 0>, Red }", 36, "this array holds vectors: cannot assign a colour"),
    ("#declare A = array[2] { <1, 2, 3>, <1, 2, 3, 4> }", 36,
     "this array holds vectors: cannot assign a 4d-vector"),
    ("#declare A = array[2] { <1, 2>, <1, 2, 3> }", 33, "this array holds uv vectors: cannot assign a vector"),
    ("#declare A = array[2]; #declare A[0] = rgb 1; #declare A[1] = x;", 63,
     "array 'A': this array holds colours: cannot assign a vector"),
]


@pytest.mark.parametrize("line, column, message", REFUSED, ids=[r[0] for r in REFUSED])
def test_what_povray_refuses_is_refused_at_its_place(povray, tmp_path, line, column, message):
    text = '#version 3.7;\n#include "colors.inc"\n' + line
    scene = write_scene(tmp_path, "refused.pov", text)
    extra = [f"+L{povray.include_dir}"] if povray.include_dir else []
    proc = subprocess.run([povray.exe, "-D", "+W8", "+H8", "-GR", "-GS", "-GW", "+FN", f"+O{tmp_path / 'x.png'}",
                           *extra, scene.name], cwd=tmp_path, capture_output=True, text=True, timeout=60)
    assert "line 3: Parse Error" in proc.stdout + proc.stderr
    with pytest.raises(SceneError) as e:
        parse_text(text, "t.pov")
    assert (e.value.line, e.value.column) == (3, column) and e.value.message.startswith(message), e.value

