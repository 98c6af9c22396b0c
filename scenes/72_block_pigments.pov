// Block patterns with a whole pigment per block: checker, hexagon, brick, square and
// triangular given pigments (patterned, transformed) instead of colours.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -9> look_at <0, 0, 0> angle 45 }
light_source { <-5, 10, -8> color rgb 1 }
#declare Stripes = pigment { gradient x color_map { [0 rgb <0.9, 0.2, 0.1>] [1 rgb <0.9, 0.8, 0.1>] } scale 0.3 }
plane { y, -1 pigment { checker pigment { Stripes } pigment { bozo scale 0.2 } scale 2 } }
sphere { <-3, 0, 0>, 1 pigment { hexagon pigment { rgb <0.2, 0.3, 0.9> } pigment { Stripes rotate 45*y }
  pigment { granite scale 2 } scale 0.3 rotate 90*x } }
box { <-1, -1, -1>, <1, 1, 1> pigment { brick pigment { rgb 0.9 } pigment { agate } scale 0.15 } rotate 30*y }
sphere { <3, 0, 0>, 1 pigment { square pigment { Stripes } pigment { rgb <0.2, 0.8, 0.3> } pigment { rgb 0.1 }
  pigment { bozo scale 0.1 } scale 0.4 } }
sphere { <0, 0, -3>, 0.8 pigment { triangular pigment { rgb 1 } pigment { spotted scale 0.1 }
  scale 0.3 rotate 90*x } }
