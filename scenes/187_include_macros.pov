// Macros of POV-Ray's own include files as a third-party scene uses them: shapes3.inc's
// Round_Cylinder_Tube (its warnings are strings spanning lines, its Rounded_Tube's parameter list ends
// with a comma), Segment_of_Torus, Round_Box, Column_N, Pyramid_N, shapes2.inc's solids and
// transforms.inc's Reorient_Trans.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "shapes.inc"
#include "shapes2.inc"
#include "shapes3.inc"
#include "transforms.inc"
camera { location <0, 4, -9> look_at <0, 0.8, 0> angle 50 }
light_source { <5, 10, -6> color rgb 1 }
light_source { <-6, 6, -3> color rgb 0.4 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.6 scale 0.7 } }
object { Segment_of_Torus(1.0, 0.25, 220) pigment { Red } translate <-3, 0.3, 0> }
object { Round_Box(<-0.6,0,-0.6>, <0.6,1.2,0.6>, 0.15, 0) pigment { Green } translate <-1, 0, 1> }
object { Column_N(6, 0.5, 1.5) pigment { Blue } translate <1, 0, 1> }
object { Pyramid_N(5, 0.8, 0.3, 1.4) pigment { Yellow } translate <3, 0, 0> }
object { Round_Cylinder_Tube(<0,0,0>, <0,1,0>, 0.6, 0.1, 1, 0) pigment { Orange } translate <0, 0, -1.5> }
object { Tetrahedron scale 0.5 pigment { Cyan } Reorient_Trans(y, <1,1,0>) translate <-2, 0.6, -2> }
object { HalfCone_Y pigment { Magenta } scale 0.5 translate <2, 0.5, -2> }
