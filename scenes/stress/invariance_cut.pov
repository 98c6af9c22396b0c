// STRESS: position and scale invariance on a scene the tolerances were not
// tuned on. A thin torus, a box with a hole cut through it (faces inside the
// cut are lit and shadowed) and a sphere on a checkered plane, with cast
// shadows, all inside a large sky-coloured sphere (so the scene's extent is
// 1000 times its detail: tolerances sized by the extent would be too large for
// the detail once it is scaled down). compare.stress renders twins of it with
// everything (camera, light, objects) scaled by 1e-4 .. 1e4 or translated up to
// 1e7 by `StressT`.
// EXPECT: a stable renderer gives the same image for every twin (>= 99.95%
// of pixels within 2/255 of the origin twin); no pixel is NaN or infinite.
#version 3.7;
#ifndef (StressT) #declare StressT = transform { scale 1 } #end
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 3.2, -5> look_at <0, 0.6, 0> angle 55 transform StressT }
light_source { <-4, 7, -5> color rgb 1 transform StressT }
background { color rgb <0.1, 0.1, 0.2> }
sphere { 0, 1000 hollow pigment { color rgb <0.1, 0.1, 0.2> } finish { ambient 1 diffuse 0 } no_shadow transform StressT }
plane { y, 0 pigment { checker color rgb 1 color rgb <0.2, 0.3, 0.4> scale 0.5 } transform StressT }
sphere { <1.6, 0.7, 0.3>, 0.7 pigment { color rgb <1, 0.4, 0.1> } finish { phong 0.5 } transform StressT }
difference {
  box { <-2.4, 0, -0.6>, <-0.6, 1.4, 0.6> }
  cylinder { <-1.5, 0.7, -1>, <-1.5, 0.7, 1>, 0.4 }
  box { <-3, 0.9, -0.15>, <0, 1.1, 0.15> }
  pigment { color rgb <0.2, 0.8, 0.3> }
  transform StressT
}
torus { 0.8, 0.03 rotate <70, 0, 20> translate <0.2, 1.3, -1.2> pigment { color rgb <0.3, 0.4, 1> } transform StressT }
