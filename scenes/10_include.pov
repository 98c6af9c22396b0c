// #include of POV-Ray's colors.inc, a local include, and colour arithmetic.
#version 3.7;
#include "colors.inc"
#include "inc/palette.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0, 0> }
light_source { <3, 5, -5> color White }
background { color MidnightBlue * 0.5 }
sphere { <-1.5, 0, 0>, 0.9 pigment { color Coral } }
sphere { < 0,   0, 0>, 0.9 pigment { color (Red + Blue) / 2 } }
sphere { < 1.5, 0, 0>, 0.9 pigment { color Pale(Green) } finish { Shiny } }
