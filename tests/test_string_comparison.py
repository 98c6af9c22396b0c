"""String comparisons in conditions, as POV-Ray 3.7 has them: where a comparison starts with a
string, the two strings are compared as C's strcmp compares them (mesh_camera's macros test
``#if (c_file != "")``; povc stopped there: "expected an expression")."""
import pytest

from debug_output import povc_lines, povray_lines, write_scene
from sdl import SceneError, parse_text

SCENE = r"""#version 3.7;
#declare A = "abc";
#declare Cases = array[9] { (A != ""), (A = "abc"), ("b" < "c"), ("abd" <= A), (A >= "abc"),
  (concat(A, "x") > "abc"), ((A = "abc") + 1), (A = "abc" & 0), (!(A = "ABC")) }
#for (I, 0, 8)
  #debug concat("|", str(Cases[I], 0, 0), "\n")
#end
#if (substr(A, 2, 2) = "bc") #debug "|substr\n" #end
#while (A != "abc") #end
#debug "|done\n"
sphere { 0, 1 }
"""


def test_string_comparisons_match_povrays_debug_output(povray, tmp_path):
    scene = write_scene(tmp_path, "strings.pov", SCENE)
    assert povc_lines(scene) == povray_lines(povray, scene)
    assert povc_lines(scene)[:3] == ["|1", "|1", "|1"]


def test_a_string_compared_with_a_number_is_refused_with_its_place():
    with pytest.raises(SceneError) as e:
        parse_text('#declare A = "abc";\n#if (A = 1) #end', "t.pov")
    assert str(e.value).startswith("t.pov:2:")
