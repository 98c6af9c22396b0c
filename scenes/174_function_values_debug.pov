// Pattern, pigment and vector functions, eval_pigment and colour values printed with #debug, each
// line compared with POV-Ray's own (tests/test_issue19_scenes.py): .x/.y/.z of vector functions,
// .red/.gray/.hf/.filter of pigment functions, pattern functions, internal functions of
// functions.inc, colour-map entries whose colour starts with a float (its five terms), colour
// values one after another without commas under #version 3.1; the picture shows the same functions.
#version 3.7;
global_settings { assumed_gamma 1 }
#include "colors.inc"
#include "functions.inc"
#macro P(S) #debug concat("|", S, "\n") #end
#macro V(X) P(vstr(5, X, ",", 0, 4)) #end
#macro F(X) P(str(X, 0, 4)) #end
#declare Pig = function { pigment { gradient x color_map { [0 0.5*Red] [0.5 Green filter 0.5] [1 rgbt <0, 0, 1, 0.5>] } } }
#declare Pat = function { pattern { bozo scale 0.4 } }
#declare Agate = function { pattern { agate agate_turb 0.6 } }
#declare Vec = function { transform { rotate <10, 20, 30> translate <1, 2, 3> } }
#declare Mix = function { Pig(x, y, z).red * 0.5 + Pat(x, y, z) * Pig(x, y, z).gray }
#declare Hf = function { Pig(x, y, z).hf + Pig(x, y, z).filter }
#for (I, 0, 1, 0.25)
  V(Pig(I, 0, 0)) F(Hf(I, 0.3, 0)) F(Pig(I, 0, 0).filter) F(Pig(I, 0, 0).transmit)
  F(Pat(I, 0.2, 0.7)) F(Agate(I, 0.5, 0.1)) F(Mix(I, 0.1, 0.2))
  F(Vec(I, 1, 0).x) F(Vec(I, 1, 0).y) F(Vec(I, 1, 0).z)
  F(f_sphere(I, 0.5, 0.25, 0.8)) F(f_torus(I, 0.2, 0.3, 1, 0.25)) F(f_noise3d(I * 3, 1.7, 0.2))
  F(f_ridged_mf(I, 0.3, 0.6, 0.5, 2, 5, 0.8, 1.2, 1)) F(f_granite(I, 0.4, 0.9))
  V(eval_pigment(pigment { function { Pig(x, y, z).red } color_map { [0 Black] [1 0.5*Red] } }, <I, 0, 0>))
  V(eval_pigment(pigment { marble color_map { [0 White] [1 0.75*Blue] } turbulence 0.5 }, <I, 0.2, 0.3>))
#end
#declare Kf = 0.25;
V(eval_pigment(pigment { gradient y color_map { [0 Kf*Red] [1 sin(1)*Blue] } }, <0, 0.5, 0>))
#version 3.1;
#macro M(A, B) V(A) V(B) #end
M(Red*0.5 filter 1 Blue transmit 0.5)
#declare Arr = array[2] {Red*0.5 filter 1 Green*2 transmit 1}
V(Arr[0]) V(Arr[1])
#version 3.7;

camera { location <0, 0, -4> look_at 0 angle 50 }
light_source { <-3, 5, -6>, 1 }
background { rgb 0.1 }
box { <-1.6, -1.1, 0>, <-0.05, 0.4, 0.1> pigment { function { Pig(x * 0.6 + 1, y, z).red } scale 1 } }
box { <0.05, -1.1, 0>, <1.6, 0.4, 0.1> pigment { function { Mix(x, y, z) } color_map { [0 Navy] [1 Gold] } } }
sphere { <0, 1, 0>, 0.55 pigment { function { f_granite(x, y, z) } } finish { phong 0.4 } }
