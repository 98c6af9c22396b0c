"""What stands between ``#switch (V)`` and its first #case or #range: POV-Ray runs the directives
and macro calls found there (sdl/directives/conditionals.py) and stops on anything else, such as an
object.  Compared with POV-Ray's #debug text in one run."""
import pytest

import sdl
from debug_output import povc_lines, povray_lines, write_scene
from sdl.errors import SceneError

SCENE = r'''#version 3.7;
#macro Say(S) #debug concat("|", S, "\n") #end
#declare A = 0;
#switch (2)
  #declare A = A + 1;
  #debug "|before\n"
  Say("macro before")
  #if (A = 1) Say("if before") #else Say("else before") #end
  #local I = 0;
  #while (I < 2) Say(str(I, 0, 0)) #local I = I + 1; #end
  #case (1) Say("one") #break
  #case (2) Say("two")
  #case (3) Say("three") #break
  #else Say("other")
#end
#switch (7)
  Say("before none")
  #case (1) Say("one")
#end
#switch (5) #declare B = 1; #range (4, 6) Say(concat("range ", str(B, 0, 0))) #end
Say(concat("A=", str(A, 0, 0)))
'''


def test_directives_before_the_first_case_run_as_in_povray(povray, tmp_path):
    scene = write_scene(tmp_path, "switch_opening.pov", SCENE)
    expected = povray_lines(povray, scene)
    assert expected[:3] == ["|before", "|macro before", "|if before"] and "|before none" in expected
    assert povc_lines(scene) == expected


@pytest.mark.parametrize("body, place", [
    ("#switch (1)\n  sphere { 0, 1 }\n  #case (1)\n#end\n", ":3:3:"),
    ("#macro M() sphere { 0, 1 } #end\n#switch (1)\n  M()\n  #case (1)\n#end\n", ":2:12:"),
])
def test_an_object_before_the_first_case_is_povrays_error(tmp_path, body, place):
    """POV-Ray: "#switch not followed by #case or #range." at the object (inside a macro too)."""
    scene = tmp_path / "switch_object.pov"
    scene.write_text("#version 3.7;\n" + body)
    with pytest.raises(SceneError, match="#switch not followed by #case or #range") as error:
        sdl.load_scene(str(scene), width=8, height=8)
    assert place in str(error.value)
