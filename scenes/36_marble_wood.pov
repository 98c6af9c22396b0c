// Classic turbulence: marble and wood (turbulence inside the pattern), triangle and sine waves.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0.3, 0> }
light_source { <4, 6, -5> color rgb 1 }
plane { y, -1 pigment { wood turbulence 0.3 scale 0.4 } }
sphere { <-1.3, 0.2, 0>, 1 pigment { marble turbulence 1.2 color_map { [0 rgb <0.9,0.9,0.85>] [0.7 rgb <0.5,0.45,0.4>] [1 rgb 0.1] } scale 0.5 } }
sphere { <1.3, 0.2, 0>, 1 pigment { marble turbulence <0.8, 0.3, 0.5> octaves 4 omega 0.6 lambda 2.5 sine_wave scale 0.3 } }
box { <-0.4, -1, -2>, <0.4, -0.2, -1.2> pigment { wood color_map { [0 rgb <0.8,0.5,0.2>] [1 rgb <0.4,0.2,0.1>] } scale 0.1 rotate x*80 } }
