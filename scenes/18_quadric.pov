// quadric: shapes.inc's ellipsoid, infinite cylinder, paraboloid and hyperboloid, clipped by CSG.
#version 3.7;
#include "shapes.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0, 0> }
light_source { <4, 6, -5> color rgb 1 }
plane { y, -1.2 pigment { color rgb 0.7 } }
object { Ellipsoid scale <1, 0.6, 0.8> translate <-2, 0, 0> pigment { color rgb <1, 0.4, 0.3> } }
intersection { object { Cylinder_Y } box { -1, 1 } scale 0.7 pigment { color rgb <0.3, 0.6, 1> } }
intersection { object { Paraboloid_Y } plane { y, 1 } scale 0.8 translate <2, -1, 0> pigment { color rgb <0.4, 0.9, 0.4> } }
intersection { object { Hyperboloid_Y } box { -1, 1 } scale 0.6 translate <0, 0, 2> pigment { color rgb <0.9, 0.9, 0.3> } }
