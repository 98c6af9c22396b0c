// STRESS: literal scale. Every number of the scene is written multiplied by
// StressS (1 here; compare.stress makes twins with StressS = 1e-3 and 1e3), so
// the shapes' own numbers are small or large, not a unit shape placed by a
// transform: a polygon, a prism, a sor, a lathe, triangles, a mesh, a disc, a
// box, a blob and a plane, lit by a light that casts their shadows. The twins
// are StressT-able too (a transform of the whole scene).
// EXPECT: a stable renderer gives the same image at every literal scale
// (>= 99.95% of pixels within 2/255 of the unit twin); no pixel is NaN or
// infinite.
#version 3.7;
#ifndef (StressS) #declare StressS = 1; #end
#ifndef (StressT) #declare StressT = transform { scale 1 } #end
#declare S = StressS;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 4.2, -6.5>*S look_at <0, 0.7, 0>*S angle 58 transform StressT }
light_source { <-4, 8, -5>*S color rgb 1 transform StressT }
background { color rgb <0.1, 0.1, 0.2> }
plane { y, -0.001*S pigment { checker color rgb 1 color rgb <0.2, 0.3, 0.4> scale 0.5*S } transform StressT }
polygon { 5, <-3.2, 0.2, -1.6>*S, <-2.2, 0.2, -1.6>*S, <-2.2, 1.4, -1.2>*S, <-3.2, 1.4, -1.2>*S, <-3.2, 0.2, -1.6>*S
  pigment { color rgb <0.9, 0.3, 0.3> } transform StressT }
prism { linear_sweep linear_spline 0*S, 0.9*S, 5,
  <-1.6, -0.5>*S, <-0.8, -0.5>*S, <-0.8, 0.3>*S, <-1.6, 0.3>*S, <-1.6, -0.5>*S
  pigment { color rgb <0.3, 0.9, 0.3> } transform StressT }
prism { cubic_spline 0*S, 0.5*S, 8,
  <0.9, -1.8>*S, <1.4, -1.6>*S, <1.9, -1.2>*S, <1.4, -0.6>*S, <0.9, -1.2>*S, <1.4, -1.6>*S, <1.9, -1.2>*S, <1.4, -0.6>*S
  pigment { color rgb <0.9, 0.9, 0.3> } transform StressT }
sor { 5, <0, 0>*S, <0.5, 0>*S, <0.3, 0.6>*S, <0.45, 1.2>*S, <0.6, 1.4>*S
  translate <-0.2, 0, 0.9>*S pigment { color rgb <0.3, 0.5, 1> } transform StressT }
lathe { linear_spline 4, <0.2, 0>*S, <0.6, 0>*S, <0.4, 0.8>*S, <0.2, 0.8>*S
  translate <1.1, 0, 0.6>*S pigment { color rgb <1, 0.5, 0.9> } transform StressT }
lathe { cubic_spline 6, <0, 0>*S, <0.4, 0>*S, <0.5, 0.3>*S, <0.2, 0.6>*S, <0.35, 0.9>*S, <0, 1.0>*S
  translate <2.4, 0, -0.3>*S pigment { color rgb <0.5, 1, 0.9> } transform StressT }
triangle { <-0.4, 0.05, -1.9>*S, <0.4, 0.05, -1.7>*S, <0, 0.9, -1.8>*S pigment { color rgb <1, 0.6, 0.2> } transform StressT }
mesh {
  triangle { <2.6, 0.6, 1.4>*S, <3.4, 0.6, 1.4>*S, <3.0, 1.5, 1.2>*S }
  smooth_triangle { <2.6, 0.6, 1.4>*S, <0, 0, -1>, <3.0, 1.5, 1.2>*S, <-0.3, 0.3, -1>, <2.4, 1.3, 1.0>*S, <-0.6, 0, -1> }
  pigment { color rgb <0.7, 0.7, 0.7> } transform StressT }
disc { <-2.0, 0.8, 1.2>*S, <0.2, 1, -0.6>, 0.6*S, 0.2*S pigment { color rgb <0.6, 0.3, 1> } transform StressT }
box { <-3.3, 0, 0.2>*S, <-2.5, 0.5, 1.0>*S pigment { color rgb <0.2, 0.8, 0.8> } transform StressT }
blob { threshold 0.6
  sphere { <-0.4, 0.5, -0.6>*S, 0.5*S, 1 }
  cylinder { <-0.1, 0.5, -0.6>*S, <0.5, 0.9, -0.6>*S, 0.3*S, 1 }
  pigment { color rgb <1, 0.8, 0.5> } transform StressT }
