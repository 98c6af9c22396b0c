// STRESS: self-shadowing ("acne") on smooth surfaces, at every scale. One
// sphere lit from the side, so that much of the lit region is at grazing
// light (N.L small), where a shadow ray starting on the surface is most
// likely to hit the surface it left. Twins: translated 1e5 and 1e6, scaled
// 1e-4 and 1e4 (camera and light moved with the sphere).
// EXPECT: every pixel whose normal faces the light is lit: no isolated dark
// pixels in the lit region (compare.stress counts lit-region pixels darker
// than half their analytic diffuse shade); the image equals the origin twin.
#version 3.7;
#ifndef (StressT) #declare StressT = transform { scale 1 } #end
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at <0, 0, 0> angle 45 transform StressT }
light_source { <10, 2, 0> color rgb 1 transform StressT }
background { color rgb 0 }
sphere { <0, 0, 0>, 1.2 pigment { color rgb <0.9, 0.9, 0.9> } finish { ambient 0.05 diffuse 0.9 } transform StressT }
