// spiral1 and spiral2 (their number of arms, the triangle wave), with turbulence, which they take twice.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -5.5> look_at <0, 0.2, 0> angle 60 }
light_source { <4, 8, -6> color rgb 1 }
plane { y, -1 pigment { spiral1 5 color_map { [0 rgb <0.2, 0.3, 0.5>] [1 rgb <0.9, 0.9, 0.7>] } rotate <90, 0, 0> scale 0.5 } }
sphere { <-2.1, 0, 0>, 0.9 pigment { spiral1 3 scale 0.4 } }
sphere { <0, 0, 0>, 0.9
  pigment { spiral2 4 color_map { [0 rgb <0.6, 0.1, 0.1>] [1 rgb <1, 0.9, 0.5>] } scale 0.5 rotate <30, 20, 0> } }
sphere { <2.1, 0, 0>, 0.9
  pigment { spiral1 2 turbulence 0.3 octaves 4 sine_wave color_map { [0 rgb <0, 0.3, 0>] [1 rgb <0.8, 1, 0.6>] }
            scale 0.5 } }
