// lemon.pov's picture built of POV-Ray 3.7 shapes, for POV-Ray 3.7 to render (tests/test_lemon.py
// compares povc's lemons with it).  Each lemon is the intersection of the spindle torus's solid,
// the inverse of its quartic (outside the apple or inside the lemon: the quartic is the product
// of the two tori's equations) and the cylinder between the rims; the meridian circle is found
// from the rims as the oracle finds it (tests/oracles/lemon.py), a sphere when its centre is on
// the axis; an open one is the quartic's lemon clipped by the torus and the cylinder.
#version 3.7;
#include "transforms.inc"
global_settings { assumed_gamma 1 }
camera { location <0, 2.2, -7.5> look_at <0, 0.1, 0> angle 52 }
light_source { <4, 8, -6> rgb 1 }
light_source { <-6, 3, -3> rgb 0.35 shadowless }
background { rgb <0.25, 0.3, 0.4> }
plane { y, -1.3 pigment { checker rgb 0.35 rgb 0.75 } }

#macro Lemon_Parts(Apex, ApexR, Base, BaseR, Inner, Open)
  #local Len = vlength(Apex - Base);
  #local OnAxis = (ApexR * ApexR + Len * Len - BaseR * BaseR) / (2 * Len);
  #local R = max(Inner, sqrt(BaseR * BaseR + OnAxis * OnAxis));
  #local Chord = <ApexR - BaseR, Len, 0>;
  #local Half = vlength(Chord) / 2;
  #local Across = <Len, BaseR - ApexR, 0> / (2 * Half);
  #local Mid = <BaseR + ApexR, Len, 0> / 2;
  #local Reach = sqrt(max(R * R - Half * Half, 0));
  #local C = Mid + Reach * Across;
  #if ((Mid - Reach * Across).x < C.x) #local C = Mid - Reach * Across; #end
  #local M = -C.x;
  #local Widest = R - M;
  #if (C.y < 0) #local Widest = BaseR; #end
  #if (C.y > Len) #local Widest = ApexR; #end
  #local K = M * M - R * R;
  #if (M > 1e-7 * Len)
    #local Side = polynomial { 4, xyz(4, 0, 0): 1, xyz(0, 4, 0): 1, xyz(0, 0, 4): 1, xyz(2, 2, 0): 2, xyz(2, 0, 2): 2,
                 xyz(0, 2, 2): 2, xyz(2, 0, 0): 2 * K - 4 * M * M, xyz(0, 2, 0): 2 * K,
                 xyz(0, 0, 2): 2 * K - 4 * M * M, xyz(0, 0, 0): K * K
                 sturm inverse translate C.y * y }
    #local Apple = torus { M, R translate C.y * y }
    // (open: the apple's own branch of the quartic lies on the torus; a torus a little thinner leaves it out)
    #local Thinner = torus { M, R - 1e-4 * Len translate C.y * y }
  #else
    #local Side = sphere { C.y * y, R }
    #local Apple = sphere { C.y * y, R + Len }
    #local Thinner = Apple
  #end
  #local Between = cylinder { 0, Len * y, Widest * 1.01 }
  #if (Open)
    object { Side clipped_by { object { Thinner } object { Between } } Reorient_Trans(y, Apex - Base) translate Base }
  #else
    intersection { object { Side } object { Apple } object { Between } Reorient_Trans(y, Apex - Base) translate Base }
  #end
#end
#macro Lemon_As_CSG(Apex, ApexR, Base, BaseR, Inner) Lemon_Parts(Apex, ApexR, Base, BaseR, Inner, false) #end

#declare Lemon_Skin = texture { pigment { rgb <1, 0.85, 0.15> } finish { phong 0.6 phong_size 40 } }

object { Lemon_As_CSG(<0, 1, 0>, 0.3, <0, -1, 0>, 0.5, 1.4) texture { Lemon_Skin } translate <-2.7, 0, 0.4> }
object { Lemon_As_CSG(<0.6, 1.1, 0>, 0, <-0.6, -1.1, 0>, 0, 1.6)
         pigment { rgb <0.4, 0.85, 0.3> } finish { specular 0.4 roughness 0.03 } translate <-0.9, 0, -0.8> }
object { Lemon_As_CSG(<0, 0.6, 0>, 0.5, <0, -0.6, 0>, 0.1, 0.2) pigment { rgb <0.9, 0.4, 0.2> } translate <0.7, -0.6, -1.6> }
difference {
  Lemon_As_CSG(<0, 1.1, 0>, 0.35, <0, -1.1, 0>, 0.35, 1.6)
  box { <-2, 0, -2>, <0, 2, 0> }
  texture { Lemon_Skin } rotate 20*y translate <0.9, 0, 0.9>
}
intersection {
  sphere { 0, 0.9 }
  object { Lemon_As_CSG(<0, 1.2, 0>, 0.2, <0, -1.2, 0>, 0.2, 2) inverse }
  pigment { rgb <0.5, 0.6, 1> } finish { phong 0.3 } translate <2.8, -0.4, 0.2>
}
#declare Small = Lemon_As_CSG(<0, 0, 0.5>, 0.15, <0, 0, -0.5>, 0.25, 0.8)
object { Small pigment { rgb <1, 0.6, 0.8> } rotate <50, 30, 0> scale 1.3 translate <2.3, 1.3, 2.2> }
object { Lemon_Parts(<0, 0.5, 0>, 0.45, <0, -0.5, 0>, 0.45, 0.9, true) pigment { rgb <0.95, 0.95, 0.8> }
         rotate -55*x translate <-1.75, -0.75, -2.5> }
