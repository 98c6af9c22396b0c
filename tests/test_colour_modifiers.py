"""A colour's modifiers (``red green blue filter transmit``) set channels of the WHOLE expression
before them, as POV-Ray's Parse_Colour reads them: ``color 0.5*Red filter 1`` has filter 1 (not
``0.5*(Red filter 1)``), in #declare, pigments, colour maps and lights, on the tree and on the
expression-program path (a loop's second round); before 3.5 a macro argument or array element that
starts with a declared colour is a colour too.  Compared with POV-Ray 3.7's #debug output."""
from debug_output import povc_lines, povray_lines, write_scene
from sdl import parse_text

MODIFIED = r'''#version 3.7;
#include "colors.inc"
#include "functions.inc"
#macro P(N, C) #debug concat("|", N, " ", vstr(5, C, ",", 0, 4), "\n") #end
#declare A = color 0.5*Red filter 1; P("A", A)
#declare B = color rgb 1 filter 0.2+0.3; P("B", B)
#declare C = color Red transmit 0.5; P("C", C)
#declare D = color Red*0.5 + Blue filter 0.5; P("D", D)
#declare E = color -Red filter 1; P("E", E)
#declare F = color 0.5*Red filter 1 transmit 0.25*2; P("F", F)
#declare G = color rgb <1,0,0> filter 1 red 0.5; P("G", G)
#declare H = color 2*(Red+Blue)*0.5 filter 1; P("H", H)
#declare I = A*0.5; P("I", I)
P("pigment", eval_pigment(pigment { color 0.5*Red filter 1 }, <0,0,0>))
P("pigment", eval_pigment(pigment { White filter 0.99 }, <0,0,0>))
P("pigment", eval_pigment(pigment { Red*0.5 + Blue filter 0.5 }, <0,0,0>))
P("map", eval_pigment(pigment { gradient x color_map { [0 Red*0.5 filter 1] [1 White filter 0.5] } }, <0.5,0,0>))
#declare K = 0;
#while (K < 2)
  #declare W = K + 1;
  P("loop", color W*Red filter 1)
  P("loop", color -W*Blue transmit W/4)
  #declare K = K + 1;
#end
light_source { <0, 5, 0>, Red*0.5 + Blue filter 0.5 }
#version 3.1;
#macro M(X, Y) P("arg", X) P("arg", Y) #end
M(Red*0.5 filter 1, Blue transmit 0.5)
#declare Arr = array[2] {Red*0.5 filter 1, Green*2 transmit 1}
P("element", Arr[0]) P("element", Arr[1])
#version 3.7;
'''


def test_modifiers_set_channels_of_the_whole_expression_as_povray(povray, tmp_path):
    scene = write_scene(tmp_path, "modified.pov", MODIFIED)
    extra = [f"+L{povray.include_dir}"] if povray.include_dir else []
    expected = povray_lines(povray, scene, *extra)
    assert len(expected) == 21
    assert "|A 0.5000,0.0000,0.0000,1.0000,0.0000" in expected      # not filter 0.5
    assert povc_lines(scene) == expected


def test_a_light_reads_its_colour_with_modifiers_after_the_whole_expression():
    scene = parse_text('light_source { <0, 5, 0>, <1, 0, 0>*0.5 + <0, 0, 1> filter 0.5 }\n'
                       'camera { location -5 look_at 0 }\nsphere { 0, 1 pigment { rgb 1 } }\n')
    (light,) = scene.lights
    assert tuple(light.color[:3]) == (0.5, 0.0, 1.0)
