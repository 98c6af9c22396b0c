// trace() on spheres and cones as POV-Ray computes it, printed with #debug and compared with
// POV-Ray's own lines (tests/test_issue19_scenes.py): spheres moved, turned and scaled (POV-Ray
// keeps their centre) and made ellipsoids by a matrix or an uneven scale (their point found in
// their own space, so its rounding residue prints "-0.000000"), and rays exactly on a cone's cap
// edge (POV-Ray's cap wins), and a ray grazing an ellipsoid that POV-Ray counts as a miss; the
// picture shows pins stood where trace() meets them, along its normal.
#version 3.7;
global_settings { assumed_gamma 1 }
#include "transforms.inc"
#declare N = <0, 0, 0>;
#macro T(Obj, S, D)
  #local Pt = trace(Obj, S, D, N);
  #debug concat("|", vstr(3, Pt, ",", 0, 6), " ", vstr(3, N, ",", 0, 6), "\n")
#end
#declare Ball = sphere { 0, 1 }
#declare Egg = object { Ball matrix <0.8, 0.6, 0, -0.6, 0.8, 0, 0, 0, 1, 0, 0, 0> scale <1, 0.7, 1> translate <-1.3, 0, 0> }
#declare Round = object { Ball rotate <30, 45, 60> scale 0.8 translate <1.3, 0, 0> }
#declare Cap = cone { -y, 0.9, y, 0.5 rotate 20*z translate <0, -0.2, 1.5> }
T(Egg, <-0.3, 0, -5>, z) T(Egg, <5, 0, 0>, -x) T(Egg, <-1.3, 5, 0>, -y) T(Egg, <-0.3, 5, 0>, -y)
T(Round, <1.3, 0, -5>, z) T(Round, <1.3, 5, 0>, -y) T(Round, <6, 0, 0>, -x)
T(object { Ball matrix <1, 0, 0, 0.5, 1, 0, 0, 0, 1, 0, 0, 0> }, <0, 0, -5>, z)
T(object { Ball scale <1, 2, 3> rotate <30, 45, 60> }, <5, 0, 0>, -x)
T(cone { -y, 1, y, 0.5 }, <0.5, 5, 0>, -y) T(cone { -y, 1, y, 0.5 scale <2, 1, 1> }, <1, 5, 0>, -y)
T(cone { -y, 1, y, 0.5 rotate 90*x }, <0.5, 0, 5>, -z)
T(cylinder { -y, y, 1 }, <1, 5, 0>, -y)

camera { location <0, 4, -6> look_at <0, 0, 0.5> angle 55 }
light_source { <-4, 8, -6>, 1 }
background { rgb <0.2, 0.25, 0.3> }
object { Egg pigment { rgb <0.9, 0.6, 0.3> } }
object { Round pigment { rgb <0.3, 0.7, 0.9> } }
object { Cap pigment { rgb <0.6, 0.9, 0.4> } }
#declare Shapes = array[3] {Egg, Round, Cap}
#declare Pin = union { cylinder { 0, 0.25*y, 0.02 } sphere { 0.25*y, 0.05 } pigment { rgb <1, 0.2, 0.2> } }
#for (I, -2.4, 2.4, 0.3)
  #for (K, -1.2, 2.4, 0.3)
    #for (O, 0, 2)
      #local Pt = trace(Shapes[O], <I, 5, K>, -y, N);
      #if (vlength(N) > 0)
        object { Pin Reorient_Trans(y, N) translate Pt }
      #end
    #end
  #end
#end
