// agate: bands of the scalar turbulence, with agate_turb, turbulence and octaves.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0.3, 0> }
light_source { <4, 6, -5> color rgb 1 }
plane { y, -1 pigment { agate scale 0.5 } }
sphere { <-1.2, 0.2, 0>, 1 pigment { agate agate_turb 0.6 turbulence 0.3 scale 0.4 } }
sphere { <1.2, 0.2, 0>, 1 pigment { agate octaves 3 omega 0.7 color_map { [0 rgb <0.2,0.3,0.8>] [1 rgb 1] } scale 0.3 } }
