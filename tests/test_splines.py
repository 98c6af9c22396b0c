"""Splines (sdl/splines.py, sdl/directives/splines.py) and vector functions
(sdl/vector_functions.py): values compared with POV-Ray 3.7's #debug output line by line."""
import numpy as np
import pytest

from debug_output import povc_lines, povray_lines, write_scene
from sdl import SceneError, parse_text
from sdl.loader import parse_declarations
from sdl.splines import Spline

# Every method called on splines of 1 to 8 keys, before, between, on and after the keys;
# copies with a key added, a key repeated (the highest one's repeat is ignored), float
# entries (two numbers, the rest carried from the entry before), five-number entries.
CALLS = """#version 3.7;
#macro P(S) #debug concat("|", S, "\\n") #end
#macro V(N, Vv) P(concat(N, " ", vstr(5, Vv, ",", 0, 9))) #end
#declare A = spline { natural_spline
  #for (I, 0, 7) I*I*0.3, <sin(I), cos(I*1.3), I*0.5, -I> #end
}
#declare B = spline { A cubic_spline 0.7, <9, 9, 9> }
#declare C = spline { B }
#declare D = spline { quadratic_spline -1, <1,1> 2, <3,0> 0.5, <0,5> 2, <7,7>, -1, <4,4> 1.5, <2,2> }
#declare E = spline { cubic_spline 0, <1, 0.5, 0.2> 1, <0,1,0> 2, <1,2,3> 3, 0.5 4, <0,0,0,0,1> }
#declare F = spline { linear_spline 1, <1,2,3> }
#declare G = spline { cubic_spline 0, <1,2,3> 1, <3,4,5> }
#declare H = spline { natural_spline 0, 1, 1, <3,4,5> 3, 2 }
#declare A2 = A;
#macro Use(S, T) S(T) #end
#declare T = -1.5;
#while (T <= 16)
  V(concat("A", str(T,0,2)), A(T))
  V(concat("Al", str(T,0,2)), A(T, linear_spline))
  V(concat("Aq", str(T,0,2)), A2(T, quadratic_spline))
  V(concat("Ac", str(T,0,2)), A(T, cubic_spline))
  V(concat("B", str(T,0,2)), B(T))
  V(concat("C", str(T,0,2)), Use(C, T))
  V(concat("D", str(T/4,0,2)), D(T/4))
  V(concat("Dn", str(T/4,0,2)), D(T/4, natural_spline))
  V(concat("E", str(T/4,0,2)), E(T/4))
  V(concat("En", str(T/4,0,2)), E(T/4, natural_spline))
  V(concat("F", str(T,0,2)), F(T))
  V(concat("G", str(T/10,0,2)), G(T/10))
  V(concat("H", str(T/4,0,2)), H(T/4))
  V(concat("Hq", str(T/4,0,2)), H(T/4, quadratic_spline))
  V(concat("Hc", str(T/4,0,2)), H(T/4, cubic_spline))
  #declare T = T + 0.3;
#end
"""

VECTOR_FUNCTIONS = """#version 3.7;
#include "transforms.inc"
#declare Spl = function { spline { cubic_spline -0.001, <0,0,0> 0.25, <0.25,0.5,0> 0.5, <0.5,0.1,0>
                                   0.75, <0.75,0.9,0> 1.001, <1,0,0> } }
#declare P = function { Spl(x).y * 2 + Spl(x).x }
#declare Mat = transform { rotate <10, 30, 5> translate <1,2,3> scale 0.5 }
#for (I, -0.25, 1.25, 0.125)
  #debug concat("|", vstr(3, Spl(I), ",", 0, 9), " ", str(P(I, 0, 0), 0, 9), "\\n")
#end
#debug concat("|", vstr(3, vtransform(<1,0,0>, Mat), ",", 0, 9), "\\n")
#debug concat("|", vstr(3, vinv_transform(<1,0,0>, Mat), ",", 0, 9), "\\n")
#declare TF = function { transform { Mat } }
#declare G = function { TF(x, y, z).z + TF(x, y, z).x }
#debug concat("|", str(G(1, 2, 3), 0, 9), "\\n")
"""


@pytest.mark.parametrize("name, body", [("calls", CALLS), ("vector_functions", VECTOR_FUNCTIONS)])
def test_spline_values_match_povray_line_by_line(povray, tmp_path, name, body):
    """Every call prints the same numbers (9 decimals) as POV-Ray 3.7."""
    scene = write_scene(tmp_path, f"{name}.pov", body)
    extra = [f"+L{povray.include_dir}"] if povray.include_dir else []
    expected = povray_lines(povray, scene, *extra)
    assert len(expected) > 10
    assert povc_lines(scene, library_paths=[str(povray.include_dir)] if povray.include_dir else []) == expected


def test_methods_outside_and_between_keys():
    """Hand-checked values: the ends hold, cubic holds its second and last-but-one keys."""
    s = Spline("linear")
    for key, value in [(0, 0.0), (1, 1.0), (2, 4.0), (3, 9.0)]:
        s.insert(float(key), [value] * 5)
    assert s.value(-5) == [0.0, 0.0] and s.value(7) == [9.0, 9.0]
    assert s.value(1.5) == [2.5, 2.5]
    assert s.value(1.5, "quadratic")[0] == pytest.approx(2.25)      # the parabola t^2 through 0, 1, 2
    assert s.value(0.5, "cubic")[0] == 1.0 and s.value(2.5, "cubic")[0] == 4.0
    assert s.value(1.5, "cubic")[0] == pytest.approx(2.25)          # Catmull-Rom reproduces t^2
    natural = s.value(1.5, "natural")[0]
    assert 2.0 < natural < 2.5 and natural != pytest.approx(2.25)   # second derivative 0 at the ends


def test_declared_spline_is_a_value_of_its_own():
    d = parse_declarations("#declare S = spline { cubic_spline 0, <1,2,3> 1, <2,3,4> 2, <0,0,0> 3, 1 }\n"
                           "#declare T = spline { S linear_spline }\n#declare V = T(0.5);")
    assert d["S"].method == "cubic" and d["T"].method == "linear" and d["S"] is not d["T"]
    assert list(d["V"]) == [1.5, 2.5, 3.5]


@pytest.mark.parametrize("src, message", [
    ("#declare S = spline { }", "t.pov:1:21: Spline must have at least one entry."),
    ("#declare S = spline { 0, <1,2> 1 }", "a spline entry is a float and a vector"),
    ("#declare S = spline { <0,1>, <1,2> }", "a spline entry starts with a float"),
    ("#declare S = spline { 0, <1,2> }\n#declare V = S(0, bezier_spline);", "linear_spline, quadratic_spline"),
    ("#declare S = spline { 0, <1,2> 1, <2,3> cubic_spline }", "'cubic_spline' must come before"),
    ("#declare S = spline { 0, <1,2,3,4,5,6> }", "Too many components"),
    ("#declare S = spline { 0, <1,2> }\n#declare F = function { S(x) }", "cannot be called in a function"),
    ("#declare F = function(a) { spline { 0, <1,2> } }", "Function parameters for spline functions"),
    ("#declare F = function { spline { 0, <1,2> 1, <3,4> } }\n#declare G = function { F(x) }",
     "gives a vector: name the number wanted"),
])
def test_bad_splines_are_refused_at_their_place(src, message):
    with pytest.raises(SceneError) as e:
        parse_text(src, "t.pov")
    assert message in str(e.value)
    assert str(e.value).startswith("t.pov:")


def test_isosurface_of_a_spline_function_matches_povray(render_both, tmp_path):
    """A spline function's member in an isosurface (evaluated by numpy, as pigment functions are)."""
    scene = tmp_path / "spline_iso.pov"
    scene.write_text(ISO_SCENE)
    reference, ours = render_both(scene, 80, 60)
    assert np.mean(np.all(np.abs(reference.astype(int) - ours.astype(int)) <= 2, axis=-1)) >= 0.995


ISO_SCENE = """#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -4> look_at 0 }
light_source { <2, 5, -3> color rgb 1 }
#declare Spl = function { spline { natural_spline -2, <0, 0.2>, -1, <0, 0.8>, 0, <0, -0.3>, 1, <0, 0.6>, 2, <0, 0> } }
isosurface { function { y - Spl(x).y } contained_by { box { <-2, -1, -1>, <2, 1, 1> } } max_gradient 4
  pigment { color rgb <1, 0.6, 0.2> } }
"""
